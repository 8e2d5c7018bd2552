name: bad
links:
  - name: link1
    joint: {type: revolute, axis: [0, 0, 0]}
    mass: 1
