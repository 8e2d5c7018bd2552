# The 2R arm of the exam's Exercises 4 and 5 (Robotics 2, 15 July 2020): two equal links of
# length l = 0.5 m and uniformly distributed mass m = 5 kg, moving in a vertical plane under
# gravity. Standard Denavit–Hartenberg coordinates; at q = 0 the arm hangs straight down along
# the base x axis, which is the direction of gravity (g0 = 9.81 m/s²).
# Inertials are in each DH link frame, whose origin is at the link's far end: the COM of a
# uniform thin rod is at -l/2 on x, and its inertia about the COM is m l² / 12 about y and z.
name: planar-2r
gravity: [9.81, 0, 0]
dh:
  - {name: link1, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0,
     mass: 5, com: [-0.25, 0, 0], inertia: {iyy: 0.10416666666666667, izz: 0.10416666666666667}, tau_max: 100}
  - {name: link2, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0,
     mass: 5, com: [-0.25, 0, 0], inertia: {iyy: 0.10416666666666667, izz: 0.10416666666666667}, tau_max: 20}
