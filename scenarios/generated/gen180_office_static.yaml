name: gen180_office_static
map: ../../maps/office.yaml
start: [10.875, 22.975, -0.1848]
goal: [17.425, 13.925]
robot: {radius: 0.25}
timeout: 130.0
seed: 180
