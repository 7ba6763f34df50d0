name: gen050_room_04_static
map: ../../maps/generated/room_04.yaml
start: [1.875, 6.475, -1.926]
goal: [3.725, 1.625]
robot: {radius: 0.15}
timeout: 90.0
seed: 50
