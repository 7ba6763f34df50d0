name: gen040_office_static
map: ../../maps/office.yaml
start: [30.975, 28.275, -1.1771]
goal: [20.575, 17.175]
robot: {radius: 0.25}
timeout: 140.0
seed: 40
