name: gen188_office_static
map: ../../maps/office.yaml
start: [1.275, 3.575, -1.5312]
goal: [21.825, 9.625]
robot: {radius: 0.18}
timeout: 210.0
seed: 188
