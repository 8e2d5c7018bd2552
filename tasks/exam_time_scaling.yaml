# The exam's Exercise 4 (Robotics 2, 15 July 2020): a smooth trajectory of T = 3 s for the 2R arm
# under gravity overshoots both torque bounds; the peaks and the configurations where they occur
# are given. Uniform scaling t' = k t recovers feasibility: k = 1.2830 (joint 2), T' = 3.8491 s.
kind: time-scaling
name: exam-2r
robot: robots/planar-2r.yaml
duration: 3.0
tau_max: [100, 20]          # |τ_i| ≤ τ_max,i, N·m
peaks:                      # τ_i(t_i) = max τ_i(t), at q(t_i)
  - {joint: 1, q: [0.7853981633974483, 0], tau: 140}                   # q(t1) = (π/4, 0)
  - {joint: 2, q: [-0.7853981633974483, 2.356194490192345], tau: 25}   # q(t2) = (−π/4, 3π/4)
