name: gen080_office_static
map: ../../maps/office.yaml
start: [20.825, 5.475, -2.3551]
goal: [31.625, 8.175]
robot: {radius: 0.15}
timeout: 160.0
seed: 80
