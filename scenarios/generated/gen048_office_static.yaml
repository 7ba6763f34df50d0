name: gen048_office_static
map: ../../maps/office.yaml
start: [21.175, 16.625, -0.8866]
goal: [23.825, 27.425]
robot: {radius: 0.18}
timeout: 120.0
seed: 48
