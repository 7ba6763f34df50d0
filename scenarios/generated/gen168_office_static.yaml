name: gen168_office_static
map: ../../maps/office.yaml
start: [27.425, 0.575, 1.0209]
goal: [32.525, 4.975]
robot: {radius: 0.25}
timeout: 190.0
seed: 168
