# tasks/cylinder_slide.yaml on a velocity-controlled arm (issue 17): the UR5e as it is sold,
# joint velocities at 500 Hz with one control period of servo delay, and a wrist force/torque
# sensor. The law is velocity-resolved: on the motion axes the reference twist plus pose feedback,
# on the force axes (f_z, m_x, m_y) an admittance v = K_f (F_d - F), K_f derived from the contact
# stiffness for a loop gain K_f k T = 0.4, 2.5 below the critical gain with one period of delay
# (docs/hybrid-control.md, "The velocity interface").
# The same task, the same targets: f_z rms within 5 % of |f_z| = 10 N, path error within 1 mm.
kind: hybrid
name: cylinder-slide-velocity
robot: robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  payload: {shape: cylinder, radius: 0.04, height: 0.12, mass: 0.8,
            grasp: {xyz: [0, 0, 0.06], rpy: [3.141592653589793, 0, 0]}}  # base face 12 cm below the flange
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: polyline, points: [[0.45, -0.15], [0.45, 0.15], [0.30, 0.15]], blend: 0.03,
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
    artificial: {v_x: 0, v_y: 0, v_z: -0.01, w_x: 0, w_y: 0, w_z: 0}
    # Contact detection, not a load: the impact tips the base onto its rim, and only the slide's
    # force-controlled, damped moments bring it back flat (docs/hybrid-control.md, issue 13).
    until: {f_z: {below: -1}}
  - name: slide                # the hybrid task of the exam
    until: {path: end}
  - name: lift-off
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: 0.02, w_x: 0, w_y: 0, w_z: 0}
    until: {time: 1.0}
controller: {interface: velocity, rate: 500, servo_delay: 1}
sensor: {bias: [0.3, -0.2, 0.5, 0.01, -0.01, 0.005], noise: {force_sd: 0.05, torque_sd: 0.002},
         filter_hz: 0}
sim: {dt: 0.001, duration: 14.0}
expect:
  f_z: {rms: 0.5, phase: slide, settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
