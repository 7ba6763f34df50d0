name: gen060_office_static
map: ../../maps/office.yaml
start: [37.225, 16.825, 2.5799]
goal: [2.775, 27.525]
robot: {radius: 0.15}
timeout: 250.0
seed: 60
