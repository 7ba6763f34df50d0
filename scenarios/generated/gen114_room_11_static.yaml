name: gen114_room_11_static
map: ../../maps/generated/room_11.yaml
start: [9.575, 2.825, 2.757]
goal: [0.975, 6.925]
robot: {radius: 0.25}
timeout: 110.0
seed: 114
