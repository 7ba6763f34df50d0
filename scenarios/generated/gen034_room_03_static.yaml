name: gen034_room_03_static
map: ../../maps/generated/room_03.yaml
start: [5.775, 9.125, 0.1029]
goal: [1.625, 4.475]
robot: {radius: 0.15}
timeout: 90.0
seed: 34
