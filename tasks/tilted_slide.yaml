# The exam's slide on a tilted plane: the table is tilted 15 degrees about world x, and the
# cylinder slides up and down the slope with one base in full contact, pressed with 10 N along
# the plane's normal.
# Plane frame P: origin at `point`, z along `normal`, x = world x (perpendicular to the normal
# here), y = z × x up the slope. The path is given in P's x and y.
# Task frame: origin at the centre of the cylinder's base, z on the plane normal, x along the path
# tangent. Natural constraints (face-on-plane, frictionless): f_x = f_y = 0, v_z = 0,
# w_x = w_y = 0, m_z = 0. Artificial: v_x = path speed, v_y = 0, f_z = -10 N, m_x = m_y = 0,
# w_z = 0.
kind: hybrid
name: tilted-slide
robot: robots/ur5e.yaml
scene:
  plane: {point: [0, 0, 0.05], normal: [0, -0.25881904510252074, 0.9659258262890683], friction: 0.0}
  payload: {shape: cylinder, radius: 0.04, height: 0.12, mass: 0.8,
            grasp: {xyz: [0, 0, 0.06], rpy: [3.141592653589793, 0, 0]}}
task_frame: {origin: payload-base-center, z: plane-normal, x: path-tangent}
contact: {type: face-on-plane, friction: 0.0}
path: {type: polyline, points: [[0.45, -0.12], [0.45, 0.10], [0.33, 0.10]], blend: 0.03,
       speed: 0.05, accel: 0.25}
constraints:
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
sim: {dt: 0.001, duration: 12.0}
expect:
  f_z: {rms: 0.1, max: 0.5, phase: slide, settle: 0.3}
  v_y: {rms: 0.001, phase: slide, settle: 0.3}
  path_error: {max: 0.0005, phase: slide, settle: 0.3}
