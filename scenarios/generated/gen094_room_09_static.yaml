name: gen094_room_09_static
map: ../../maps/generated/room_09.yaml
start: [7.625, 3.575, 1.3897]
goal: [3.925, 8.275]
robot: {radius: 0.22}
timeout: 90.0
seed: 94
