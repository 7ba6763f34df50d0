name: gen128_office_static
map: ../../maps/office.yaml
start: [17.075, 12.725, 1.0648]
goal: [28.775, 19.225]
robot: {radius: 0.18}
timeout: 130.0
seed: 128
