# A stylus tracing a contour: a sphere-tipped stylus (a 1 cm sphere, the point contact) is pressed
# onto a frictionless table with 5 N and drawn along a curved contour at 3 cm/s, keeping its
# orientation.
# Task frame: origin at the sphere's lowest point (its contact point while the stylus stays
# upright), z on the table normal, x along the contour's tangent.
# Natural constraints (point-on-plane: the table blocks only v_z, and a frictionless point contact
# transmits only the normal force): v_z = 0; f_x = f_y = 0, m_x = m_y = m_z = 0. Artificial:
# v_x = path speed, v_y = 0 (stay on the contour), f_z = -5 N, w_x = w_y = w_z = 0 (moments are
# free at a point, so the orientation is held by motion control).
kind: hybrid
name: stylus-contour
robot: robots/ur5e.yaml
scene:
  plane: {height: 0.0, friction: 0.0}
  payload: {shape: sphere, radius: 0.01, mass: 0.05,
            grasp: {xyz: [0, 0, 0.05], rpy: [3.141592653589793, 0, 0]}}  # tip 6 cm below the flange
task_frame: {origin: payload-base-center, z: plane-normal, x: path-tangent}
contact: {type: point-on-plane}
path: {type: spline, points: [[0.40, -0.10], [0.46, -0.04], [0.42, 0.03], [0.48, 0.10]],
       speed: 0.03, accel: 0.15}
constraints:
  artificial: {v_x: path-speed, v_y: 0, f_z: -5, w_x: 0, w_y: 0, w_z: 0}
phases:
  - name: tare
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: 0, w_x: 0, w_y: 0, w_z: 0}
    until: {time: 0.5}
  - name: approach
    in_contact: false
    artificial: {v_x: 0, v_y: 0, v_z: -0.01, w_x: 0, w_y: 0, w_z: 0}
    until: {f_z: {below: -1}}
  - name: trace
    until: {path: end}
sim: {dt: 0.001, duration: 14.0}
expect:
  f_z: {rms: 0.25, phase: trace, settle: 0.3}
  path_error: {max: 0.001, phase: trace, settle: 0.3}
  m_x: {max: 0.001, phase: trace, settle: 0.3}   # the natural constraints, measured
  m_y: {max: 0.001, phase: trace, settle: 0.3}
