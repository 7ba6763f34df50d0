name: gen172_office_static
map: ../../maps/office.yaml
start: [3.575, 14.325, -0.5488]
goal: [25.425, 17.475]
robot: {radius: 0.18}
timeout: 160.0
seed: 172
