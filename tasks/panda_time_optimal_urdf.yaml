# A Franka Emika Panda read from its URDF (robots/panda.urdf), the chain from panda_link0 to the
# hand's tool centre point; the torque limits (87 N·m joints 1-4, 12 N·m joints 5-7) are the
# URDF joints' effort limits. A motion through three waypoints (a natural cubic spline in joint
# space, traversed with a quintic time law in 0.3 s) is too fast for them: uniform scaling slows
# it by the worst instant's factor, the time-optimal retiming (TOPP-RA) keeps a joint at a bound.
kind: time-scaling
name: panda-time-optimal-urdf
robot: {urdf: robots/panda.urdf, base: panda_link0, tool: panda_hand_tcp}
duration: 0.3
trajectory:
  type: waypoints
  points:
    - [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
    - [0.6, -0.3, 0.3, -1.9, 0.2, 1.8, 1.2]
    - [1.2, 0.2, 0.5, -1.4, 0.5, 2.0, 1.6]
grid: 1000
