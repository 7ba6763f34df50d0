name: gen066_room_06_static
map: ../../maps/generated/room_06.yaml
start: [8.125, 1.575, -1.4217]
goal: [3.125, 5.925]
robot: {radius: 0.18}
timeout: 90.0
seed: 66
