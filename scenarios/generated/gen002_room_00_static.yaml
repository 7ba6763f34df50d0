name: gen002_room_00_static
map: ../../maps/generated/room_00.yaml
start: [9.325, 2.525, 0.0806]
goal: [5.725, 7.075]
robot: {radius: 0.25}
timeout: 100.0
seed: 2
