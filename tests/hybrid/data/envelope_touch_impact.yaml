# Sample 325 of tasks/campaigns/cylinder_envelope.yaml on the first 10 cm of its path: 1.42 kg on
# a 3.6 cm base pressed at -1.07 N (the support holds 0.039 N·m). The touch at 1 cm/s is a 43 N
# impact; at the switch the filtered estimate reads f_z -15.4 N and moments (-0.42, 0.30) N·m.
# tests/hybrid/envelope_test.cpp.
kind: hybrid
name: cylinder-envelope
robot: ../../../tasks/robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  solver_iterations: 30
  contact_erp: 0.8
  payload: {shape: cylinder, radius: 0.03633648331361696, height: 0.23724133210000656, mass: 1.4156904840278788, grasp: top-face}
  joint_friction: 0.5595657534525112
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: polyline, points: [[0.41644965572776316, -0.15], [0.4275797, -0.0506303]], speed: 0.06474536159501153, accel: 0.8285506815745426}
constraints:
  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -1.067470286029895, m_x: 0, m_y: 0, w_z: 0}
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
    payload: {mass_scale: 1.0726215150040619, inertia_scale: 0.6556866724969962, com_offset: [0.0018695800765333266, -0.0002665348775187414, -0.0006741261972045701]}
    link_mass_scale: 1.011286734385946
sensor: {bias: [-1.6589366915042698, 0.4895927616416169, 1.5208313603724877, 0.09415353068227242, -0.051804805797024615, -0.05364763846456147], noise: {force_sd: 0.1882427531994665, torque_sd: 0.00023009235898929745}, filter_hz: 0, delay_steps: 1}
sim: {dt: 0.001, duration: 120.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}
