# Turning a crank: the gripper holds the crank's handle; the handle can only turn about the
# crank's axle. The task frame is fixed at the axle with z along it (here the axle is
# horizontal, along world y, so the crank turns in a vertical plane).
# Natural constraints (revolute-crank, a revolute pair about z): v_x = v_y = v_z = 0,
# w_x = w_y = 0 (the axle's bearings block every motion but the rotation), m_z = 0 (a
# frictionless axle resists no torque about itself). Artificial: f_x = f_y = f_z = 0,
# m_x = m_y = 0 (do not load the bearings), w_z = 0.5 rad/s ramped up in 0.5 s (turn).
kind: hybrid
name: turn-crank
robot: robots/ur5e.yaml
task_frame: {origin: [0.45, 0.0, 0.3], z: world-y, x: world-x}
contact: {type: revolute-crank}
constraints:
  artificial: {f_x: 0, f_y: 0, f_z: 0, m_x: 0, m_y: 0,
               w_z: {ramp: {from: 0, to: 0.5, duration: 0.5}}}
phases:
  - name: turn
    until: {time: 6.0}
sim: {dt: 0.001, duration: 6.0}
expect:
  f_x: {rms: 0.5}
  f_y: {rms: 0.5}
  w_z: {rms: 0.02, settle: 0.5}
