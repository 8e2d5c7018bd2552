# Peg-in-hole insertion: a cylindrical peg, already aligned with and inside the mouth of a
# vertical hole, is pushed down 4 cm with zero lateral force and zero moments so that it
# centres itself in the hole.
# Task frame: fixed in the world at the hole's mouth, z along the hole axis (pointing out of the
# hole), x and y across it.
# Natural constraints (peg-in-hole, a cylindrical pair): v_x = v_y = 0, w_x = w_y = 0 (the hole
# blocks lateral motion and tilting), f_z = 0, m_z = 0 (a frictionless hole resists neither
# sliding along nor turning about its axis). Artificial: f_x = f_y = 0, m_x = m_y = 0 (comply
# laterally), v_z = -0.01 m/s (insert) with a trapezoidal profile, w_z = 0.
kind: hybrid
name: peg-in-hole
robot: robots/ur5e.yaml
scene:
  payload: {shape: cylinder, radius: 0.01, height: 0.08, mass: 0.1, grasp: {xyz: [0, 0, 0.04]}}
task_frame: {origin: [0.45, 0.0, 0.0], x: world-x, z: world-z}
contact: {type: peg-in-hole}
constraints:
  natural: {v_x: 0, v_y: 0, w_x: 0, w_y: 0, f_z: 0, m_z: 0}
  artificial: {f_x: 0, f_y: 0, m_x: 0, m_y: 0, w_z: 0,
               v_z: {trapezoid: {to: -0.01, accel: 0.02, duration: 4.5}}}
phases:
  - name: insert
    until: {time: 4.5}
sim: {dt: 0.001, duration: 5.0}
expect:
  f_x: {rms: 0.2}
  f_y: {rms: 0.2}
