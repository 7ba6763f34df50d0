name: gen064_office_static
map: ../../maps/office.yaml
start: [3.275, 17.075, -0.1722]
goal: [3.875, 23.475]
robot: {radius: 0.22}
timeout: 90.0
seed: 64
