# Sample 193 of tasks/campaigns/cylinder_envelope_spline.yaml: 3.0 kg, 23.6 cm tall, on a 2.3 cm
# base pressed at -1.94 N (the support holds 0.045 N·m), at 0.19 m/s over 0.80 N·m·s/rad of joint
# friction. With the moments' proportional term on every step the base goes from rim to rim 0.38 s
# into the slide. Measured without the joint disturbance observer (joint_observer_hz: 0): with it the
# sample meets its targets with the term on every step too, the observer cancelling the 0.80
# N·m·s/rad that drove the rocking. tests/hybrid/envelope_test.cpp.
kind: hybrid
name: cylinder-envelope-spline
robot: ../../../tasks/robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  solver_iterations: 30
  contact_erp: 0.8
  payload: {shape: cylinder, radius: 0.023357183482415125, height: 0.23637408678838703, mass: 3.0133321114938383, grasp: top-face}
  joint_friction: 0.7967484552338223
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: spline, points: [[0.4718898765299836, -0.17450659287549689], [0.38528562052744636, -0.027883722974019504], [0.4519041774492951, 0.05489939255416911], [0.4018084278159054, 0.1604024200996135]], speed: 0.18552078078247372, accel: 0.8767916254359521}
constraints:
  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -1.9351339958418947, m_x: 0, m_y: 0, w_z: 0}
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
  joint_observer_hz: 0
  model:
    payload: {mass_scale: 0.6804752117611685, inertia_scale: 0.7953334684629358, com_offset: [0.0050850397210539435, 0.0009866133917534672, -0.004478642350815974]}
    link_mass_scale: 1.083157835249325
sensor: {bias: [0.7716335143115316, 1.758911388127593, 0.1536533895191834, 0.020368849608646183, -0.07574031699727828, -0.025877137043754023], noise: {force_sd: 0.11441352497021645, torque_sd: 0.004972267649388161}, filter_hz: 0, delay_steps: 0}
sim: {dt: 0.001, duration: 10.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}
