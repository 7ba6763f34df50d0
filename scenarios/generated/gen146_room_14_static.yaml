name: gen146_room_14_static
map: ../../maps/generated/room_14.yaml
start: [1.325, 3.625, 1.9725]
goal: [5.875, 6.075]
robot: {radius: 0.22}
timeout: 90.0
seed: 146
