name: bad
gravity: [0, 0, minus-nine]
links:
  - name: link1
    joint: {type: prismatic, axis: [1, 0, 0]}
    mass: 1
