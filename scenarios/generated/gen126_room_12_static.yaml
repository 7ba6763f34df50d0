name: gen126_room_12_static
map: ../../maps/generated/room_12.yaml
start: [7.575, 8.125, -1.8701]
goal: [1.425, 8.425]
robot: {radius: 0.22}
timeout: 90.0
seed: 126
