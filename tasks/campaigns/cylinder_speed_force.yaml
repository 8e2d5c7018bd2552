# A small grid over the cylinder task (tasks/cylinder_slide.yaml): path speed against the normal
# force, nine samples. `taskframe sweep tasks/campaigns/cylinder_speed_force.yaml` runs them, two
# at a time on a 2-core machine, and writes out/cylinder-speed-force/{results.csv,summary.json,
# report.html}.
kind: campaign
name: cylinder-speed-force
base: ../cylinder_slide.yaml
design: grid
vary:
  path.speed: {values: [0.03, 0.05, 0.08]}
  constraints.artificial.f_z: {range: {from: -14, to: -8, steps: 3}}
