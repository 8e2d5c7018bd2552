kind: time-scaling
name: csv-2r
robot: ../../../tasks/robots/planar-2r.yaml
tau_max: [100, 20]
trajectory: {type: csv, file: two_r.csv}
grid: 400
