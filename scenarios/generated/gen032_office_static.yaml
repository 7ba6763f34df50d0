name: gen032_office_static
map: ../../maps/office.yaml
start: [38.375, 14.225, -3.0764]
goal: [19.275, 22.475]
robot: {radius: 0.15}
timeout: 160.0
seed: 32
