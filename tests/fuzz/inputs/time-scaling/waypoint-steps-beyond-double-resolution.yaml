# A UR5e e-optimal retiming (TOPP-RA) along the the report.
kind: time-scaling
name: ur5eraibert-craig
robot: robots/ur5e.yaml
duration: 0.35
trajectory:
  type: waypoints
  points:
    - [0.0, -1.5707963267948966, 115707963267948966, -1.5707963267948966, -1.5707963267948966, 0.0]
    - [0.8, -1.0, 1.2, -1.8, -1.5707963267948966, 0.5]
    - [1.6, -0.4, 0.6, -1.7, -1.2, 1.0]
grid: 1000
