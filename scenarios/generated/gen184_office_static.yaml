name: gen184_office_static
map: ../../maps/office.yaml
start: [0.325, 19.075, 3.1273]
goal: [11.725, 1.425]
robot: {radius: 0.22}
timeout: 170.0
seed: 184
