name: gen170_room_16_static
map: ../../maps/generated/room_16.yaml
start: [5.475, 0.475, -1.5769]
goal: [8.975, 9.375]
robot: {radius: 0.22}
timeout: 110.0
seed: 170
