# Regulation of a Franka Emika Panda read from its URDF (robots/panda.urdf: Franka's kinematics,
# Gaz et al.'s identified inertial parameters), simulated in Bullet: from the "ready" pose to a
# goal 0.3-0.5 rad away on every joint, with a feedback-linearizing law (a double pole at -6 on
# every joint) and PD control with gravity cancellation.
kind: regulation
name: panda-regulation-urdf
robot: robots/panda.urdf
initial: {q: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785], qd: [0, 0, 0, 0, 0, 0, 0]}
goal: {q: [0.4, -0.4, 0.3, -1.9, 0.3, 1.9, 0.4]}
laws:
  - law: feedback-linearization
    gains: {poles: [[-6, -6], [-6, -6], [-6, -6], [-6, -6], [-6, -6], [-6, -6], [-6, -6]]}
  - law: pd-gravity-cancellation
    gains: {kp: [300, 300, 300, 300, 60, 60, 20], kd: [40, 40, 40, 40, 8, 8, 2]}
sim: {dt: 0.001, duration: 3.0, substeps: 10, hold: midpoint}
expect: {final_error: 1.0e-3}
