# Sample 111 of tasks/campaigns/cylinder_envelope_arc.yaml: 3.53 kg on a 3.5 cm base pressed at -1.04 N
# (the support holds 0.034 N·m), the model's payload 36 % heavy, 0.77 N·m·s/rad of unmodelled joint
# friction. The touch at 1 cm/s bounces the base off the plane and it lands on its rim; how it turns
# back decides whether its last landing falls inside the 0.3 s of settling. tests/hybrid/envelope_test.cpp.
kind: hybrid
name: cylinder-envelope-arc
robot: ../../../tasks/robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  solver_iterations: 30
  contact_erp: 0.8
  payload: {shape: cylinder, radius: 0.035232570750693006, height: 0.04337297219223512, mass: 3.5265931871220326, grasp: top-face}
  joint_friction: 0.7739680175303317
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: arc, center: [0.42596599136470736, 0.02374323851818501], radius: 0.04961087024207163, start: -2.6721684543161524, sweep: 1.338693299309981, speed: 0.023432647862132557, accel: 0.5790609474123356}
constraints:
  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -1.035331325740078, m_x: 0, m_y: 0, w_z: 0}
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
    payload: {mass_scale: 1.356818655734973, inertia_scale: 1.3219512574658994, com_offset: [0.00492169202771044, 0.004314607602358659, -0.003311716258667898]}
    link_mass_scale: 0.9261190820058426
sensor: {bias: [-0.8652929320563705, -0.8552403034664224, -0.3911353182567112, -0.042646001304988634, -0.09488847311428283, -0.05622565065217507], noise: {force_sd: 0.18010915287968288, torque_sd: 0.00399227051891792}, filter_hz: 0, delay_steps: 1}
sim: {dt: 0.001, duration: 80.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}
