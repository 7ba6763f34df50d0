name: gen152_office_static
map: ../../maps/office.yaml
start: [11.025, 14.775, -0.1497]
goal: [32.325, 11.675]
robot: {radius: 0.25}
timeout: 160.0
seed: 152
