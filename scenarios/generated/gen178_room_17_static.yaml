name: gen178_room_17_static
map: ../../maps/generated/room_17.yaml
start: [0.925, 5.725, -1.7682]
goal: [7.275, 7.475]
robot: {radius: 0.15}
timeout: 90.0
seed: 178
