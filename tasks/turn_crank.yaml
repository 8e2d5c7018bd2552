# Turning a crank: the gripper holds the crank's handle, 10 cm from a vertical axle; the handle
# can only turn about the axle, whose bearing has 0.2 N·m of Coulomb friction.
# Task frame: fixed at the axle, in the plane of the handle's base, z along the axle, x towards
# the handle's start.
# Natural constraints (revolute-crank, a revolute pair about z): v_x = v_y = v_z = 0,
# w_x = w_y = 0 (the bearing blocks every motion but the rotation), m_z = 0 (a frictionless axle
# resists no torque about itself; here its friction is a disturbance on w_z). Artificial:
# f_x = f_y = f_z = 0, m_x = m_y = 0 (do not load the bearing), w_z = 0.5 rad/s ramped up in
# 0.5 s (turn, about 100 degrees).
kind: hybrid
name: turn-crank
robot: robots/ur5e.yaml
scene:
  payload: {shape: cylinder, radius: 0.015, height: 0.08, mass: 0.2,
            grasp: {xyz: [0, 0, 0.04], rpy: [3.141592653589793, 0, 0]}}  # the handle
  crank: {center: [0.45, 0.0, 0.05], axis: [0, 0, 1], radius: 0.1, friction_torque: 0.2}
task_frame: {origin: [0.45, 0.0, 0.05], x: world-x, z: world-z}
contact: {type: revolute-crank}
constraints:
  artificial: {f_x: 0, f_y: 0, f_z: 0, m_x: 0, m_y: 0,
               w_z: {ramp: {from: 0, to: 0.5, duration: 0.5}}}
phases:
  - name: turn
    until: {time: 3.5}
sim: {dt: 0.001, duration: 3.5}
expect:                        # after the grasp's first 0.1 s: the closed chain's first solver
  f_x: {rms: 0.5, settle: 0.1}  # step carries the arm's weight for one step (f_z -13 N at t = 1 ms)
  f_y: {rms: 0.5, settle: 0.1}
  f_z: {rms: 0.5, settle: 0.1}
  w_z: {rms: 0.02, settle: 0.5}
