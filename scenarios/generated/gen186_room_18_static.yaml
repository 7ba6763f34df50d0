name: gen186_room_18_static
map: ../../maps/generated/room_18.yaml
start: [1.875, 2.425, 1.6016]
goal: [8.625, 9.025]
robot: {radius: 0.22}
timeout: 100.0
seed: 186
