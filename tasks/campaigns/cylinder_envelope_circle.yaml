# Issue 13's envelope on whole circles (radius 3-10 cm, either direction, from any start angle,
# anywhere in the UR5e's part of the plane): 200 Latin-hypercube samples of
# cylinder_envelope_circle_base.yaml, the other keys drawn as in cylinder_envelope.yaml (the
# polyline campaign), judged by the same targets on Bullet's ground truth.
#   taskframe sweep tasks/campaigns/cylinder_envelope_circle.yaml
# The figures: docs/hybrid-control.md, "The envelope campaign".
kind: campaign
name: cylinder-envelope-circle
base: cylinder_envelope_circle_base.yaml
design: latin-hypercube
samples: 200
seed: 1
vary:
  # The task: force, payload, path.
  constraints.artificial.f_z: {log-uniform: [-100, -1]}      # N, pressing 1 to 100 N
  scene.payload.mass: {log-uniform: [0.05, 5.0]}              # kg
  scene.payload.radius: {uniform: [0.01, 0.10]}               # m
  scene.payload.height: {uniform: [0.02, 0.25]}               # m, gripped at its top face
  path.speed: {log-uniform: [0.005, 0.25]}                    # m/s
  path.accel: {uniform: [0.05, 1.0]}                          # m/s^2
  path.radius: {uniform: [0.03, 0.10]}                        # m
  path.direction: {values: [ccw, cw]}
  path.start: {uniform: [-3.14, 3.14]}                        # rad, the start's angle
  path.center.0: {uniform: [0.38, 0.45]}                      # m, world x
  path.center.1: {uniform: [-0.10, 0.10]}                     # m, world y
  # The sensor: noise, bias, a delay.
  sensor.noise.force_sd: {uniform: [0, 0.2]}                  # N
  sensor.noise.torque_sd: {uniform: [0, 0.01]}                # N m
  sensor.bias.0: {uniform: [-2, 2]}                           # N
  sensor.bias.1: {uniform: [-2, 2]}
  sensor.bias.2: {uniform: [-2, 2]}
  sensor.bias.3: {uniform: [-0.1, 0.1]}                       # N m
  sensor.bias.4: {uniform: [-0.1, 0.1]}
  sensor.bias.5: {uniform: [-0.1, 0.1]}
  sensor.delay_steps: {values: [0, 1]}                        # samples
  # The controller's model, wrong: payload mass and inertia x0.5-1.5, its centre of mass up to
  # 1 cm off (each component up to 1/sqrt(3) cm), link masses x0.9-1.1; the plant's joints have
  # viscous friction the model does not know.
  controller.model.payload.mass_scale: {uniform: [0.5, 1.5]}
  controller.model.payload.inertia_scale: {uniform: [0.5, 1.5]}
  controller.model.payload.com_offset.0: {uniform: [-0.0057, 0.0057]}   # m
  controller.model.payload.com_offset.1: {uniform: [-0.0057, 0.0057]}
  controller.model.payload.com_offset.2: {uniform: [-0.0057, 0.0057]}
  controller.model.link_mass_scale: {uniform: [0.9, 1.1]}
  scene.joint_friction: {uniform: [0, 1.0]}                   # N m s/rad
