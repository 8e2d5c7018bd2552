kind: time-scaling
name: bad-csv
robot: ../../../tasks/robots/planar-2r.yaml
trajectory: {type: csv, file: bad_row.csv}
