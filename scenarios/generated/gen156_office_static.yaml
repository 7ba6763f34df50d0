name: gen156_office_static
map: ../../maps/office.yaml
start: [31.275, 26.575, 0.0181]
goal: [3.125, 13.275]
robot: {radius: 0.22}
timeout: 210.0
seed: 156
