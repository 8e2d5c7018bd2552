# Wiping a table along a circle with a constant normal force: a pad (the payload's base face) is
# pressed flat onto the table, which has Coulomb friction mu = 0.3, and moved once around a circle
# of radius 0.08 m at 4 cm/s.
# Task frame: origin at the pad's centre, z on the table normal, x along the circle's tangent.
# Natural constraints: v_z = 0, w_x = w_y = 0 (the table blocks them). With friction the contact
# also transmits tangential force (Coulomb: f_t = mu |f_z| against the slip while sliding), so the
# contact implies nothing on x, y and rz; this file treats f_x = f_y = m_z = 0 as the natural
# constraints of the frictionless idealisation, and the friction force (4.5 N along x, measured)
# as a disturbance on the motion axes: the controller feeds it forward from Coulomb's law with
# contact.friction, the commanded normal force and centre of pressure, and the motion loop's
# integral rejects what that model misses.
# Artificial: v_x = path speed, v_y = 0 (stay on the circle), f_z = -15 N (constant wiping force),
# m_x = m_y = 0 (keep the pad flat), w_z = 0 (do not spin the pad).
kind: hybrid
name: wipe-circle
robot: robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.3}
  payload: {shape: cylinder, radius: 0.05, height: 0.06, mass: 0.5,
            grasp: {xyz: [0, 0, 0.03], rpy: [3.141592653589793, 0, 0]}}  # base face 6 cm below the flange
task_frame: {origin: payload-base-center, z: plane-normal, x: path-tangent}
contact: {type: face-on-plane, friction: 0.3}
path: {type: circle, center: [0.45, 0.0], radius: 0.08, start: 0, direction: ccw, speed: 0.04,
       accel: 0.2}
constraints:
  natural: {v_z: 0, w_x: 0, w_y: 0, f_x: 0, f_y: 0, m_z: 0}
  artificial: {v_x: path-speed, v_y: 0, f_z: -15, m_x: 0, m_y: 0, w_z: 0}
phases:
  - name: approach
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: -0.01, w_x: 0, w_y: 0, w_z: 0}
    until: {any: [{f_z: {below: -12}}, {time: 3.0}]}
  - name: wipe
    until: {path: end}
sim: {dt: 0.001, duration: 20.0}
expect:
  f_z: {rms: 0.15, phase: wipe, settle: 0.3}
  path_error: {max: 0.001, phase: wipe, settle: 0.3}
  v_x: {rms: 0.001, phase: wipe, settle: 0.3}  # m/s: the friction disturbance rejected
