name: gen096_office_static
map: ../../maps/office.yaml
start: [35.475, 15.975, -1.5789]
goal: [39.575, 25.875]
robot: {radius: 0.15}
timeout: 110.0
seed: 96
