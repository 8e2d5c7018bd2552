# The robot of the exam's Exercises 1 and 2 (Robotics 2, 15 July 2020): a cart on a horizontal
# rail at height h = 1 m carrying a planar 3R arm of three equal links l = 1 m. The generalized
# coordinates are the cart position q1 and the *absolute* angles q2, q3, q4 of the links with
# respect to the base x axis (not DH relative angles): `coordinates: absolute`.
# The exam leaves the inertial data symbolic; these values are an example (uniform rods).
name: rail-3r
gravity: [0, -9.81, 0]
links:
  - name: cart
    joint: {type: prismatic, axis: [1, 0, 0], origin: {xyz: [0, 1, 0]}}
    mass: 10
    com: [0, 0, 0]
    inertia: {ixx: 0, iyy: 0, izz: 0}
  - name: link2
    joint: {type: revolute, axis: [0, 0, 1], origin: {xyz: [0, 0, 0]}}
    mass: 2
    com: [0.5, 0, 0]
    inertia: {iyy: 0.16666666666666666, izz: 0.16666666666666666}
  - name: link3
    joint: {type: revolute, axis: [0, 0, 1], origin: {xyz: [1, 0, 0]}}
    mass: 2
    com: [0.5, 0, 0]
    inertia: {iyy: 0.16666666666666666, izz: 0.16666666666666666}
  - name: link4
    joint: {type: revolute, axis: [0, 0, 1], origin: {xyz: [1, 0, 0]}}
    mass: 1
    com: [0.5, 0, 0]
    inertia: {iyy: 0.08333333333333333, izz: 0.08333333333333333}
tool: {xyz: [1, 0, 0], rpy: [0, 0, 0]}
coordinates: absolute
