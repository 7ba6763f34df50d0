name: gen012_office_static
map: ../../maps/office.yaml
start: [28.525, 24.325, 1.6317]
goal: [11.075, 28.325]
robot: {radius: 0.22}
timeout: 220.0
seed: 12
