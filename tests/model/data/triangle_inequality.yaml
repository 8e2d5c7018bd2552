name: bad
links:
  - name: link1
    joint: {type: revolute, axis: [0, 0, 1]}
    mass: 1
    inertia: {ixx: 0.1, iyy: 0.1, izz: 0.5}
