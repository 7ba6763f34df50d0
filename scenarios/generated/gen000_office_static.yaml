name: gen000_office_static
map: ../../maps/office.yaml
start: [23.325, 19.375, -2.8841]
goal: [3.375, 15.825]
robot: {radius: 0.25}
timeout: 170.0
seed: 0
