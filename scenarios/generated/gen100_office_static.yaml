name: gen100_office_static
map: ../../maps/office.yaml
start: [0.475, 27.625, 1.2107]
goal: [26.925, 4.375]
robot: {radius: 0.15}
timeout: 240.0
seed: 100
