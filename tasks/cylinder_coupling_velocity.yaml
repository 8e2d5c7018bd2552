# Decoupling test 4 on the velocity interface (issue 17): tasks/cylinder_coupling.yaml's task,
# path and steps on a position/velocity-controlled arm (joint velocity motors at 500 Hz, one
# period of servo delay, the admittance law) pressing on a compliant plane of 3e6 N/m.
# The wrist sensor averages over the control period (`sampling: period-mean`): a sensor read at
# the tick's instant misses the servo's one-step velocity changes that the wrench estimate's
# inertial term subtracts, and that alone puts 209 % on m_y after the v_x step
# (docs/hybrid-control.md, "The sensor's sampling"). The approach is at 4 mm/s: at 1 cm/s the
# impact on this stiff plane bounces the payload off it for 0.1 s.
kind: hybrid
name: cylinder-coupling-velocity
robot: robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0, stiffness: 3.0e+6}
  payload: {shape: cylinder, radius: 0.04, height: 0.12, mass: 0.8,
            grasp: {xyz: [0, 0, 0.06], rpy: [3.141592653589793, 0, 0]}}  # base face 12 cm below the flange
  solver_iterations: 100
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: polyline, points: [[0.45, -0.15], [0.45, 0.10]], blend: 0.03,
       speed: 0.05, accel: 0.25}
constraints:
  natural:    {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -10, m_x: 0, m_y: 0, w_z: 0}
phases:
  - name: tare                 # payload hanging free above the plane: tare the wrist sensor
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: 0, w_x: 0, w_y: 0, w_z: 0}
    until: {time: 0.5}
  - name: approach             # guarded move down along -z until the plane pushes back
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: -0.004, w_x: 0, w_y: 0, w_z: 0}
    until: {f_z: {below: -8}}
  - name: slide                # the hybrid task of the exam
    until: {path: end}
  - name: lift-off
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: 0.02, w_x: 0, w_y: 0, w_z: 0}
    until: {time: 1.0}
controller: {interface: velocity, rate: 500, servo_delay: 1}
sensor: {bias: [0.3, -0.2, 0.5, 0.01, -0.01, 0.005], noise: {force_sd: 0.05, torque_sd: 0.002},
         filter_hz: 0, sampling: period-mean}
sim: {dt: 0.001, duration: 12.0}
coupling:
  phase: slide
  after: 0.6           # s into the slide, past the 0.3 s settling
  observe: 0.4         # s
  steps: {v_x: 0.01, v_y: 0.002, f_z: -2.0, m_x: 0.02, m_y: 0.02, w_z: 0.02}
  max: 0.05            # every off-diagonal entry, normalized by its row's own response
expect:
  f_z: {rms: 0.1, max: 0.5, phase: slide, settle: 0.3}
  v_y: {rms: 0.001, phase: slide, settle: 0.3}
  path_error: {max: 0.0005, phase: slide, settle: 0.3}
