name: gen078_room_07_static
map: ../../maps/generated/room_07.yaml
start: [5.475, 0.875, 0.5412]
goal: [1.875, 4.925]
robot: {radius: 0.22}
timeout: 100.0
seed: 78
