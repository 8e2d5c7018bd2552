name: bad
links:
  - name: link1
    joint: {type: revolute, axis: [0, 0, 1]}
    mass: 1
    inertia: {ixx: 1, iyy: 1, izz: 1, ixy: 2}
