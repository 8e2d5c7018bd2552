# A UR5e pick-to-place motion through three waypoints (a natural cubic spline in joint space,
# traversed with a quintic time law in 0.35 s). It is too fast for the torque limits in the robot
# file (150 N·m base/shoulder/elbow, 28 N·m wrists). Uniform scaling slows the whole motion by
# the worst instant's factor; the time-optimal retiming (TOPP-RA) along the same path keeps one
# joint at a bound at every instant and is markedly faster. Compare the two in the report.
kind: time-scaling
name: ur5e-time-optimal
robot: robots/ur5e.yaml
duration: 0.35
trajectory:
  type: waypoints
  points:
    - [0.0, -1.5707963267948966, 1.5707963267948966, -1.5707963267948966, -1.5707963267948966, 0.0]
    - [0.8, -1.0, 1.2, -1.8, -1.5707963267948966, 0.5]
    - [1.6, -0.4, 0.6, -1.7, -1.2, 1.0]
grid: 1000
