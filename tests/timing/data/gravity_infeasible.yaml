# Joint 2's bound (10 N·m) is below its largest gravity torque, m g0 l/2 = 12.2625 N·m at
# q1 + q2 = π/2 (exam, Exercise 4, eq. 1): the quintic passes through q1 + q2 = π/2, so no time
# scaling can make the motion feasible.
kind: time-scaling
name: gravity-infeasible
robot: ../../../tasks/robots/planar-2r.yaml
duration: 2.0
tau_max: [100, 10]
trajectory: {type: quintic, q_start: [0, 0], q_end: [1.2, 1.0]}
grid: 200
