name: bad
dh:
  - {type: revolute, a: 0.5, alpha: 0, d: .inf, theta: 0, mass: 1}
