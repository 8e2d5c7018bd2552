# The base of the full-circle envelope campaign (cylinder_envelope_circle.yaml):
# cylinder_envelope_base.yaml with the path a whole circle instead of the polyline, everything
# else the same (the envelope's targets as the task's own expectations, relative to the sampled
# force; the grasp on the top face; the default gains; the controller's payload relative to the
# plant's).
# - sim.duration covers the slowest speed over the largest circle (0.005 m/s over 2 pi x 0.1 m:
#   126 s); a run ends when its last phase does.
kind: hybrid
name: cylinder-envelope-circle
robot: ../robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  solver_iterations: 30
  contact_erp: 0.8
  payload: {shape: cylinder, radius: 0.04, height: 0.12, mass: 0.8, grasp: top-face}
  joint_friction: 0.0
task_frame:
  origin: payload-base-center
  z: plane-normal
  x: path-tangent
contact: {type: face-on-plane, friction: 0.0}
path: {type: circle, center: [0.40, 0.0], radius: 0.08, start: 0, direction: ccw, speed: 0.05,
       accel: 0.25}
constraints:
  natural:    {f_x: 0, f_y: 0, v_z: 0, w_x: 0, w_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -10, m_x: 0, m_y: 0, w_z: 0}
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
    payload: {mass_scale: 1.0, inertia_scale: 1.0, com_offset: [0, 0, 0]}
    link_mass_scale: 1.0
sensor: {bias: [0.3, -0.2, 0.5, 0.01, -0.01, 0.005], noise: {force_sd: 0.05, torque_sd: 0.002},
         filter_hz: 0, delay_steps: 0}
sim: {dt: 0.001, duration: 140.0}
expect:
  f_z: {rms: {relative: 0.02, at_least: 0.05}, max: {relative: 0.10, at_least: 0.3}, phase: slide,
        settle: 0.3}
  path_error: {max: 0.001, phase: slide, settle: 0.3}
  tilt: {max: 0.0017453292519943296, phase: slide, settle: 0.3}   # 0.1 deg
