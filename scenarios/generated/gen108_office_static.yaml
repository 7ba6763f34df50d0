name: gen108_office_static
map: ../../maps/office.yaml
start: [9.525, 12.975, -1.9808]
goal: [38.975, 4.675]
robot: {radius: 0.15}
timeout: 220.0
seed: 108
