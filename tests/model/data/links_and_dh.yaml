name: bad
links:
  - name: link1
    joint: {type: revolute, axis: [0, 0, 1]}
    mass: 1
dh:
  - {type: revolute, a: 0.5, mass: 1}
