name: gen052_office_static
map: ../../maps/office.yaml
start: [25.275, 18.675, -2.9196]
goal: [14.375, 0.725]
robot: {radius: 0.15}
timeout: 160.0
seed: 52
