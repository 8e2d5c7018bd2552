# Sample 128 of tasks/campaigns/cylinder_envelope.yaml on the first 10 cm of its path: 3.94 kg on
# a 3.5 cm base pressed at -1.12 N, the controller's payload 40 % heavy with its centre of mass
# 5 mm off. The touch at 1 cm/s is a 67 N impact, and the estimate then reads f_z -29 N and
# moments (-0.88, 0.45) N·m. tests/hybrid/envelope_test.cpp.
kind: hybrid
name: cylinder-envelope
robot: ../../../tasks/robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  solver_iterations: 30
  contact_erp: 0.8
  payload: {shape: cylinder, radius: 0.034874317212627216, height: 0.13622090828374384, mass: 3.9439717889999635, grasp: top-face}
  joint_friction: 0.03541943469096455
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: polyline, points: [[0.4178920106332564, -0.15], [0.4285339, -0.0505679]], speed: 0.06107644213272963, accel: 0.0914062702783526}
constraints:
  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -1.1223484081000836, m_x: 0, m_y: 0, w_z: 0}
phases:
  - name: tare
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: 0, w_x: 0, w_y: 0, w_z: 0}
    until: {time: 0.5}
  - name: approach
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: -0.01, w_x: 0, w_y: 0, w_z: 0}
    until: {f_z: {below: -1}}
  - name: slide
    until: {path: end}
  - name: lift-off
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: 0.02, w_x: 0, w_y: 0, w_z: 0}
    until: {time: 1.0}
controller:
  model:
    payload: {mass_scale: 1.4028494909497597, inertia_scale: 0.5895618444889058, com_offset: [-0.002604860058113617, 0.0041857952236508955, 0.0016378182175482972]}
    link_mass_scale: 0.9706425397634553
sensor: {bias: [-0.9915752618341875, 1.3553162444481441, -0.8602582002956183, 0.015385879333352823, 0.017699479750322183, -0.01309417607292554], noise: {force_sd: 0.040542701896586104, torque_sd: 0.006398780502893148}, filter_hz: 0, delay_steps: 1}
sim: {dt: 0.001, duration: 120.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}
