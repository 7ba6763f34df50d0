name: gen144_office_static
map: ../../maps/office.yaml
start: [26.925, 5.225, 1.9742]
goal: [20.525, 1.175]
robot: {radius: 0.22}
timeout: 100.0
seed: 144
