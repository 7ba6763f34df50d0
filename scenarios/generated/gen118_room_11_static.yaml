name: gen118_room_11_static
map: ../../maps/generated/room_11.yaml
start: [1.475, 1.175, -2.3565]
goal: [4.675, 9.075]
robot: {radius: 0.22}
timeout: 110.0
seed: 118
