name: gen162_room_16_static
map: ../../maps/generated/room_16.yaml
start: [7.325, 8.775, 1.1669]
goal: [0.925, 9.325]
robot: {radius: 0.15}
timeout: 90.0
seed: 162
