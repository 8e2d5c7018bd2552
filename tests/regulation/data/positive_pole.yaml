# A bad regulation task: a pole in the right half-plane (line 9, column 26).
kind: regulation
name: positive-pole
robot: ../../../tasks/robots/planar-2r.yaml
initial: {q: [0.3, -0.4]}
goal: {q: [1.2, 0.6]}
laws:
  - law: feedback-linearization
    gains: {poles: [[-5, 2], [-5, -10]]}
