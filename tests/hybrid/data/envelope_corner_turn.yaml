# Sample 470 of tasks/campaigns/cylinder_envelope.yaml: 0.135 kg on a 1 cm base pressed at -1.16 N
# (the support holds 0.012 N·m), the model's link masses 6 % heavy and its payload 26 % heavy; T
# turns a quarter turn in the corner's 1.1 cm blend. The plant at Bullet's contact_erp (0.2), as the
# campaign had it then. tests/hybrid/envelope_test.cpp.
kind: hybrid
name: cylinder-envelope
robot: ../../../tasks/robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  solver_iterations: 30
  payload: {shape: cylinder, radius: 0.010254620218714854, height: 0.08849821565006881, mass: 0.13475903858151886, grasp: top-face}
  joint_friction: 0.8599346877222959
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: polyline, points: [[0.4875207811303581, -0.15], [0.45, 0.15], [0.26613520046898337, 0.15]], blend: 0.011345903532726551, speed: 0.041620372589569604, accel: 0.6372596620495189}
constraints:
  natural: {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -1.164879362010978, m_x: 0, m_y: 0, w_z: 0}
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
    payload: {mass_scale: 1.2620097523078593, inertia_scale: 1.3394822331857563, com_offset: [-0.0014283692033331954, 0.005617387011007738, -0.001752620617765096]}
    link_mass_scale: 1.0638900949050738
sensor: {bias: [1.1251441435857519, 1.3449365363120052, 0.3922473798286097, 0.0026367156075948472, 0.030935406033754165, 0.02094221537632393], noise: {force_sd: 0.11507426427931718, torque_sd: 0.0037867695905118614}, filter_hz: 0, delay_steps: 1}
sim: {dt: 0.001, duration: 120.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}
