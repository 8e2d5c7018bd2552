# PD + gravity compensation with λ_min(Kp) = 10 < α ≈ 52.8 and a goal near the upright position
# (q1 = π is straight up): q_d is an unstable equilibrium and the arm settles elsewhere.
kind: regulation
name: small-kp
robot: ../../../tasks/robots/planar-2r.yaml
initial: {q: [2.6, 0.3], qd: [0, 0]}
goal: {q: [2.8, 0.2]}
laws:
  - law: pd-gravity-compensation
    gains: {kp: [20, 10], kd: [12, 4]}
sim: {dt: 0.001, duration: 8.0, substeps: 2}
