name: gen028_office_static
map: ../../maps/office.yaml
start: [26.625, 26.825, 0.6714]
goal: [22.675, 2.475]
robot: {radius: 0.15}
timeout: 170.0
seed: 28
