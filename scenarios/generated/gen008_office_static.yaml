name: gen008_office_static
map: ../../maps/office.yaml
start: [25.025, 4.475, -0.4852]
goal: [31.125, 20.525]
robot: {radius: 0.22}
timeout: 170.0
seed: 8
