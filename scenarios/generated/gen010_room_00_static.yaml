name: gen010_room_00_static
map: ../../maps/generated/room_00.yaml
start: [0.675, 7.575, 1.9853]
goal: [9.125, 1.075]
robot: {radius: 0.25}
timeout: 120.0
seed: 10
