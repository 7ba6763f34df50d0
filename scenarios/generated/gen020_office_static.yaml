name: gen020_office_static
map: ../../maps/office.yaml
start: [29.575, 26.275, -2.6487]
goal: [14.425, 26.475]
robot: {radius: 0.25}
timeout: 130.0
seed: 20
