name: gen054_room_05_static
map: ../../maps/generated/room_05.yaml
start: [4.825, 5.425, 1.7995]
goal: [6.575, 0.475]
robot: {radius: 0.22}
timeout: 90.0
seed: 54
