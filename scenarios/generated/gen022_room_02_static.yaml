name: gen022_room_02_static
map: ../../maps/generated/room_02.yaml
start: [1.225, 2.475, 1.3289]
goal: [7.875, 5.425]
robot: {radius: 0.15}
timeout: 100.0
seed: 22
