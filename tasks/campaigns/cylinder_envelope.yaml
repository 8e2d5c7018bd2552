# Issue 13's envelope of the face-on-plane cylinder task: 500 Latin-hypercube samples of
# cylinder_envelope_base.yaml (tasks/cylinder_slide.yaml with the envelope's targets relative to
# the sampled force, the grasp on the top face, the default gains). Every sample is judged on
# Bullet's ground truth by the base file's expectations: f_z rms error <= max(2 % |f_z|, 0.05 N),
# max <= max(10 % |f_z|, 0.3 N), path error <= 1 mm, tilt <= 0.1 deg after 0.3 s of the slide,
# and the contact never lost.
#   taskframe sweep tasks/campaigns/cylinder_envelope.yaml            # all 500, on every core
#   taskframe sweep tasks/campaigns/cylinder_envelope.yaml --shard 1/25   # CI's 20 (1, 26, 51, …)
# The figures and the success map: docs/hybrid-control.md, "The envelope, measured".
kind: campaign
name: cylinder-envelope
base: cylinder_envelope_base.yaml
design: latin-hypercube
samples: 500
seed: 1
vary:
  # The task: force, payload, path.
  constraints.artificial.f_z: {log-uniform: [-100, -1]}      # N, pressing 1 to 100 N
  scene.payload.mass: {log-uniform: [0.05, 5.0]}              # kg
  scene.payload.radius: {uniform: [0.01, 0.10]}               # m
  scene.payload.height: {uniform: [0.02, 0.25]}               # m, gripped at its top face
  path.speed: {log-uniform: [0.005, 0.25]}                    # m/s
  path.accel: {uniform: [0.05, 1.0]}                          # m/s^2
  path.blend: {uniform: [0.01, 0.04]}                         # m, the corner's blend
  path.points.0.0: {uniform: [0.40, 0.50]}                    # m, the start's x (the first
  path.points.2.0: {uniform: [0.25, 0.35]}                    #   segment leans; the last's x)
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
