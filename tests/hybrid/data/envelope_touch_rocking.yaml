# Sample 139 of tasks/campaigns/cylinder_envelope.yaml on the first 1 cm of its path: 4.84 kg on
# a 2.3 cm base pressed at -1.18 N (the support holds 0.027 N·m), the model's payload 38 % light.
# The touch at 1 cm/s tips the base onto its rim; how fast that rotation is damped decides whether
# it still rocks when the 0.3 s of settling end. tests/hybrid/envelope_test.cpp.
kind: hybrid
name: cylinder-envelope
robot: ../../../tasks/robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  solver_iterations: 30
  contact_erp: 0.8
  payload: {shape: cylinder, radius: 0.022548250076990083, height: 0.05790883398491553, mass: 4.841987379743479, grasp: top-face}
  joint_friction: 0.028932606057187647
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: polyline, points: [[0.42201985351284593, -0.15], [0.4229485, -0.1400432]], speed: 0.005571560516296639, accel: 0.3802998270056353}
constraints:
  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -1.18064376529682, m_x: 0, m_y: 0, w_z: 0}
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
    payload: {mass_scale: 0.620406017040203, inertia_scale: 1.1068616864349772, com_offset: [0.0042677013524673076, 0.0011093966120378166, -0.0009894905535121849]}
    link_mass_scale: 1.022225691116242
sensor: {bias: [-1.9580760715435532, -0.021585683421262436, -1.489835762609835, 0.040845998850844834, 0.06470406162945541, 0.066498709704754], noise: {force_sd: 0.03161208769350301, torque_sd: 0.003943249046804045}, filter_hz: 0, delay_steps: 1}
sim: {dt: 0.001, duration: 10.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}
