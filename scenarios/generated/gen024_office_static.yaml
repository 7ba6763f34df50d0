name: gen024_office_static
map: ../../maps/office.yaml
start: [15.225, 17.775, -2.4606]
goal: [8.975, 21.275]
robot: {radius: 0.22}
timeout: 120.0
seed: 24
