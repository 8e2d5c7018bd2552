# Sample 15 of tasks/campaigns/cylinder_envelope_circle.yaml: 0.08 kg on a 7.3 cm base pressed at -1.06 N,
# once around an 8.3 cm circle at 0.23 m/s over 0.94 N·m·s/rad of unmodelled joint friction. The wrist
# joints' friction torques turn with the joint speeds around the circle; without the joint
# disturbance observer the moment loop trails them until the payload lifts. tests/hybrid/envelope_test.cpp.
kind: hybrid
name: cylinder-envelope-circle
robot: ../../../tasks/robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  solver_iterations: 30
  contact_erp: 0.8
  payload: {shape: cylinder, radius: 0.07342750144468284, height: 0.037607714498528386, mass: 0.0810253803522296, grasp: top-face}
  joint_friction: 0.9356331359690381
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: circle, center: [0.4210422031866242, 0.07341188159273515], radius: 0.08280060777997549, start: 0.23204956163343393, direction: cw, speed: 0.22661025309706867, accel: 0.5438188691795763}
constraints:
  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -1.0592413439755062, m_x: 0, m_y: 0, w_z: 0}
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
    payload: {mass_scale: 0.5775564190154501, inertia_scale: 1.061448067688296, com_offset: [0.0050939504755245155, 0.0001321890031600447, 0.0052959047560816215]}
    link_mass_scale: 1.0550740907088016
sensor: {bias: [0.7471072163212442, -1.359319998581363, -0.29738172879948443, 0.06323336307553173, 0.08962674050844216, -0.07864323616509655], noise: {force_sd: 0.1666890479590976, torque_sd: 0.003947976576622974}, filter_hz: 0, delay_steps: 0}
sim: {dt: 0.001, duration: 140.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}
