# The exam's Exercise 2 (Robotics 2, 15 July 2020): the rail-3r robot (l = h = 1) traces a
# circle of radius 3 centred at (7, 0) counterclockwise from P0 = (10, 0) at 1 m/s with its tool
# (task 1) while keeping its second link horizontal, q2 = 0 (task 2). `taskframe run` reports the
# min-norm augmented solution at t = 0, the singularities met, the first point where the stack is
# necessarily singular and where the circle leaves the stack's workspace.
kind: kinematic
name: rail-circle
robot: robots/rail-3r.yaml
initial_q: [8, 0, 0, -1.5707963267948966]
tasks:                      # in priority order
  - name: circle
    type: position
    components: [x, y]
    reference: {type: circle, center: [7, 0], radius: 3, start_angle: 0, speed: 1, direction: ccw}
  - name: link2-horizontal
    type: joint
    joint: 2
    reference: {type: constant, value: 0}
resolution: augmented-pseudoinverse
feedback_gain: 0            # 1/s
sim: {dt: 0.001, duration: 10}
singularity_tolerance: 1.0e-6
# The analysis covers one full turn of the circle (the default for a periodic reference).
