name: gen106_room_10_static
map: ../../maps/generated/room_10.yaml
start: [1.925, 5.775, -3.1319]
goal: [9.225, 4.925]
robot: {radius: 0.18}
timeout: 90.0
seed: 106
