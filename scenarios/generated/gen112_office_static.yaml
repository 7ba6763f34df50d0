name: gen112_office_static
map: ../../maps/office.yaml
start: [38.475, 25.575, -1.0338]
goal: [20.975, 17.575]
robot: {radius: 0.15}
timeout: 160.0
seed: 112
