name: gen030_room_02_static
map: ../../maps/generated/room_02.yaml
start: [8.375, 7.825, 2.8291]
goal: [0.575, 0.475]
robot: {radius: 0.15}
timeout: 110.0
seed: 30
