name: gen092_office_static
map: ../../maps/office.yaml
start: [37.525, 27.125, -1.9673]
goal: [30.075, 15.525]
robot: {radius: 0.15}
timeout: 130.0
seed: 92
