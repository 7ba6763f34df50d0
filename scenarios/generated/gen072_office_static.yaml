name: gen072_office_static
map: ../../maps/office.yaml
start: [15.875, 6.525, 0.4914]
goal: [7.875, 18.225]
robot: {radius: 0.25}
timeout: 130.0
seed: 72
