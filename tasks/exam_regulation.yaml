# The exam's Exercise 5 (Robotics 2, 15 July 2020) on the 2R arm of Exercise 4, simulated in
# Bullet: three regulation laws from q(0) = (0.3, -0.4) rad to q_d = (1.2, 0.6) rad, and a
# Cartesian law to p_d = (0.3, 0.6) m. Gains of the feedback-linearizing laws come from the
# exam's transients: a double pole at -5 for joint 1, poles -5 and -10 for joint 2 (Kp = (25,
# 50), Kd = (10, 15)). docs/regulation.md explains every key.
kind: regulation
name: exam-2r-regulation
robot: robots/planar-2r.yaml
initial: {q: [0.3, -0.4], qd: [0, 0]}
goal: {q: [1.2, 0.6]}
laws:
  - law: feedback-linearization
    gains: {poles: [[-5, -5], [-5, -10]]}
  - law: pd-gravity-cancellation
    gains: {kp: [60, 30], kd: [15, 8]}
  - law: pd-gravity-compensation          # uses g(q_d); needs min Kp > alpha (about 52.8 here)
    gains: {kp: [200, 100], kd: [30, 15]}
  - law: cartesian-feedback-linearization
    goal: {p: [0.3, 0.6]}
    gains: {poles: [[-4, -4], [-4, -4]]}
    det_min: 0.01                          # m²: stop when |det J| = l² |sin q2| drops below
# dt is the control period (torque held in between); Bullet runs `substeps` steps per period.
sim: {dt: 0.001, duration: 5.0, substeps: 10, hold: midpoint}
expect: {max_deviation: 1.0e-3, final_error: 1.0e-4, decay_rate_tolerance: 0.05}
