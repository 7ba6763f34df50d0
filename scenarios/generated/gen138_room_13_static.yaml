name: gen138_room_13_static
map: ../../maps/generated/room_13.yaml
start: [8.225, 2.725, -2.7071]
goal: [1.225, 8.375]
robot: {radius: 0.18}
timeout: 100.0
seed: 138
