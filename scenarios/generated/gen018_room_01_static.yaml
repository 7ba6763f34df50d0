name: gen018_room_01_static
map: ../../maps/generated/room_01.yaml
start: [6.675, 8.575, 2.6986]
goal: [8.675, 1.175]
robot: {radius: 0.18}
timeout: 110.0
seed: 18
