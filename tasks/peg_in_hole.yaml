# Peg-in-hole insertion: a cylindrical peg held 2.5 mm off the axis of a vertical hole (0.3 mm
# radial clearance, a 3 mm chamfer) is pushed down at 1 cm/s with zero lateral force and zero
# moments: the chamfer catches its tip, the compliant axes let the hole centre it, and it goes
# 4 cm deep.
# Task frame: origin at the peg's tip (the centre of its base), z along the hole axis (out of the
# hole), x and y across it; fixed orientation.
# Natural constraints (peg-in-hole, a cylindrical pair): v_x = v_y = 0, w_x = w_y = 0 (the hole
# blocks lateral motion and tilting), f_z = 0, m_z = 0 (a frictionless hole resists neither
# sliding along nor turning about its axis). Artificial: f_x = f_y = 0, m_x = m_y = 0 (comply
# laterally), v_z = -0.01 m/s (insert) with a trapezoidal profile, w_z = 0.
kind: hybrid
name: peg-in-hole
robot: robots/ur5e.yaml
scene:
  payload: {shape: cylinder, radius: 0.01, height: 0.08, mass: 0.1,
            grasp: {xyz: [0, 0, 0.04], rpy: [3.141592653589793, 0, 0]}}  # tip 8 cm below the flange
  hole: {center: [0.45, 0.0, 0.0], axis: [0, 0, 1], radius: 0.0103, depth: 0.06, chamfer: 0.003,
         misalignment: [0.002, -0.0015]}
task_frame: {origin: payload-base-center, x: world-x, z: world-z}
contact: {type: peg-in-hole}
constraints:
  natural: {v_x: 0, v_y: 0, w_x: 0, w_y: 0, f_z: 0, m_z: 0}
  artificial: {f_x: 0, f_y: 0, m_x: 0, m_y: 0, w_z: 0,
               v_z: {trapezoid: {to: -0.01, accel: 0.02, duration: 5.5}}}
phases:
  - name: insert               # from 1 cm above the mouth to 4 cm deep
    until: {time: 5.5}
sim: {dt: 0.001, duration: 5.5}
expect:
  f_x: {rms: 0.2}
  f_y: {rms: 0.2}
  m_x: {rms: 0.02}
  m_y: {rms: 0.02}
  v_z: {rms: 0.001}            # the insertion keeps its speed: no jamming
