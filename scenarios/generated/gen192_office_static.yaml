name: gen192_office_static
map: ../../maps/office.yaml
start: [24.525, 8.975, -2.8898]
goal: [19.425, 5.875]
robot: {radius: 0.15}
timeout: 100.0
seed: 192
