name: gen158_room_15_static
map: ../../maps/generated/room_15.yaml
start: [5.625, 0.475, -1.447]
goal: [1.825, 4.075]
robot: {radius: 0.25}
timeout: 90.0
seed: 158
