name: gen074_room_07_static
map: ../../maps/generated/room_07.yaml
start: [9.175, 3.575, -1.9939]
goal: [1.925, 3.775]
robot: {radius: 0.22}
timeout: 110.0
seed: 74
