name: gen120_office_static
map: ../../maps/office.yaml
start: [19.725, 9.925, -1.3032]
goal: [5.325, 17.225]
robot: {radius: 0.15}
timeout: 140.0
seed: 120
