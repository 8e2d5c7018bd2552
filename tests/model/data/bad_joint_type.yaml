name: bad
dh:
  - {type: revolute, a: 0.5, mass: 1}
  - {type: helical, a: 0.5, mass: 1}
