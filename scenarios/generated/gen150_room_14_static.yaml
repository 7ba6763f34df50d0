name: gen150_room_14_static
map: ../../maps/generated/room_14.yaml
start: [0.625, 9.175, -1.8231]
goal: [5.925, 7.275]
robot: {radius: 0.25}
timeout: 90.0
seed: 150
