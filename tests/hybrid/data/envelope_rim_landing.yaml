# Sample 157 of tasks/campaigns/cylinder_envelope_arc.yaml: 0.28 kg on a 2.3 cm base pressed at
# -3.91 N (the support holds 0.089 N·m), the controller's payload model 46 % light; the touch
# lands the base on its rim. On the campaign's plant (contact_erp 0.8). tests/hybrid/envelope_test.cpp.
kind: hybrid
name: cylinder-envelope-arc
robot: ../../../tasks/robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  contact_erp: 0.8
  solver_iterations: 30
  payload: {shape: cylinder, radius: 0.022733650187356173, height: 0.10104394121820039, mass: 0.2774978743308856, grasp: top-face}
  joint_friction: 0.6088887736110573
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: arc, center: [0.4208386937982416, -0.0239106977573805], radius: 0.08685240308877007, start: 2.658239840137927, sweep: 1.1582175884221029, speed: 0.08586374351430726, accel: 0.1479547237818407}
constraints:
  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -3.9099326329774016, m_x: 0, m_y: 0, w_z: 0}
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
    payload: {mass_scale: 0.5435411629308142, inertia_scale: 1.0918447526332948, com_offset: [0.005142761439627016, -0.005456493322170831, -0.0016222190215049274]}
    link_mass_scale: 0.9169814864029925
sensor: {bias: [-0.20889092245467134, 0.7981447524877789, -1.4053492013657336, -0.08210450070166635, 0.05792771064736685, -0.011342675149525333], noise: {force_sd: 0.044470829699673406, torque_sd: 0.006657011986107991}, filter_hz: 0, delay_steps: 1}
sim: {dt: 0.001, duration: 10.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}
