name: gen038_room_03_static
map: ../../maps/generated/room_03.yaml
start: [1.725, 4.625, 2.2306]
goal: [9.325, 9.375]
robot: {radius: 0.22}
timeout: 120.0
seed: 38
