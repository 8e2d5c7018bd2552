# tasks/ur5e_line.yaml with the UR5e read from its URDF (robots/ur5e.urdf: the same numbers as
# robots/ur5e.yaml, written as a URDF; the chain runs from base_link to the single leaf, tool0).
# The tool moves along a 0.5 m straight line in -y at 0.1 m/s (task 1) while keeping its
# orientation (task 2); the start point and orientation are the tool pose at initial_q.
kind: kinematic
name: ur5e-line-urdf
robot: robots/ur5e.urdf
initial_q: [0, -2.0, 1.6, -1.17, -1.5707963267948966, 0.3]
tasks:
  - name: line
    type: position
    components: [x, y, z]
    reference: {type: line, start: [-0.2839983705633109, -0.13329999999999997, 0.6020019180612967], end: [-0.2839983705633109, -0.6333, 0.6020019180612967], speed: 0.1}
  - name: keep-orientation
    type: orientation
    reference: {type: constant, value: [3.1408318935313164, -0.00023533063629787467, 1.2707964163099756]}
resolution: task-priority
feedback_gain: 2            # 1/s
sim: {dt: 0.002, duration: 6}
singularity_tolerance: 1.0e-6
analysis: {samples: 60, seeds: 16}
