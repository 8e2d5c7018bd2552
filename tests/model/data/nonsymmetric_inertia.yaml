name: bad
links:
  - name: link1
    joint: {type: revolute, axis: [0, 0, 1]}
    mass: 1
    inertia:
      - [1.0, 0.1, 0.0]
      - [0.2, 1.0, 0.0]
      - [0.0, 0.0, 1.0]
