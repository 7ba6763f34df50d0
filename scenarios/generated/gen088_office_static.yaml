name: gen088_office_static
map: ../../maps/office.yaml
start: [39.375, 27.425, -0.8591]
goal: [23.525, 27.375]
robot: {radius: 0.15}
timeout: 130.0
seed: 88
