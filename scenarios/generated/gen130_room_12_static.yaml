name: gen130_room_12_static
map: ../../maps/generated/room_12.yaml
start: [8.725, 8.325, 1.8645]
goal: [1.525, 2.375]
robot: {radius: 0.22}
timeout: 110.0
seed: 130
