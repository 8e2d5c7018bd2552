kind: kinematic
name: bad
robot: ../../../tasks/robots/rail-3r.yaml
initial_q: [8, 0, 0, -1.5707963267948966]
tasks:
  - name: circle
    type: position
    components: [x, y]
    reference: {type: circle, center: [7, 0], radius: 3, speed: 1}
  - name: horizontal
    type: joint
    joint: 2
    reference: {type: constant, value: [0, 1]}
sim: {dt: 0.001, duration: 1}
