name: bad
links:
  - name: link1
    joint: {type: revolute, axis: [0, 0, 1]}
    mass: 1
  - name: link2
    joint: {type: revolute, axis: [0, 1, 0], origin: {xyz: [1, 0, 0]}}
    mass: 1
coordinates: absolute
