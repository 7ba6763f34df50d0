name: gen124_office_static
map: ../../maps/office.yaml
start: [17.325, 7.775, -0.7575]
goal: [25.275, 4.075]
robot: {radius: 0.22}
timeout: 100.0
seed: 124
