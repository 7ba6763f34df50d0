name: gen004_office_static
map: ../../maps/office.yaml
start: [27.825, 29.525, 2.0787]
goal: [22.525, 23.725]
robot: {radius: 0.15}
timeout: 100.0
seed: 4
