name: gen160_office_static
map: ../../maps/office.yaml
start: [19.425, 9.475, -3.1042]
goal: [20.225, 17.375]
robot: {radius: 0.18}
timeout: 100.0
seed: 160
