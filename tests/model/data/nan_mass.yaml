name: bad
links:
  - name: link1
    joint: {type: revolute, axis: [0, 0, 1]}
    mass: .nan
