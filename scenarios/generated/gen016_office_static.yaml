name: gen016_office_static
map: ../../maps/office.yaml
start: [13.525, 4.525, -2.9556]
goal: [34.625, 24.375]
robot: {radius: 0.22}
timeout: 210.0
seed: 16
