name: gen076_office_static
map: ../../maps/office.yaml
start: [27.875, 19.875, 3.0815]
goal: [14.325, 3.425]
robot: {radius: 0.15}
timeout: 160.0
seed: 76
