name: gen044_office_static
map: ../../maps/office.yaml
start: [12.225, 17.525, -0.2312]
goal: [31.875, 12.275]
robot: {radius: 0.22}
timeout: 150.0
seed: 44
