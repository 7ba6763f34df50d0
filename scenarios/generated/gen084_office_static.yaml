name: gen084_office_static
map: ../../maps/office.yaml
start: [12.675, 22.025, 1.4319]
goal: [17.675, 18.925]
robot: {radius: 0.22}
timeout: 100.0
seed: 84
