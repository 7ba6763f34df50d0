name: gen136_office_static
map: ../../maps/office.yaml
start: [26.875, 14.625, -1.467]
goal: [30.625, 28.775]
robot: {radius: 0.25}
timeout: 130.0
seed: 136
