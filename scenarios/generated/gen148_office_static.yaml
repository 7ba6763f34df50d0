name: gen148_office_static
map: ../../maps/office.yaml
start: [0.625, 5.175, -0.6825]
goal: [13.775, 7.075]
robot: {radius: 0.18}
timeout: 180.0
seed: 148
