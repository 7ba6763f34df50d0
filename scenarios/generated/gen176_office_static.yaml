name: gen176_office_static
map: ../../maps/office.yaml
start: [18.475, 15.025, 3.0583]
goal: [34.725, 0.425]
robot: {radius: 0.15}
timeout: 190.0
seed: 176
