name: gen098_room_09_static
map: ../../maps/generated/room_09.yaml
start: [1.175, 1.125, -2.2831]
goal: [7.275, 2.475]
robot: {radius: 0.25}
timeout: 100.0
seed: 98
