name: gen104_office_static
map: ../../maps/office.yaml
start: [21.925, 5.425, 0.9883]
goal: [18.175, 24.025]
robot: {radius: 0.18}
timeout: 160.0
seed: 104
