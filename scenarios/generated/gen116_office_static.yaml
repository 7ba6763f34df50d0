name: gen116_office_static
map: ../../maps/office.yaml
start: [30.375, 14.475, -2.4052]
goal: [15.675, 9.525]
robot: {radius: 0.15}
timeout: 140.0
seed: 116
