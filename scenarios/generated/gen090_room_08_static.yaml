name: gen090_room_08_static
map: ../../maps/generated/room_08.yaml
start: [5.725, 6.275, 1.4419]
goal: [3.875, 1.625]
robot: {radius: 0.22}
timeout: 90.0
seed: 90
