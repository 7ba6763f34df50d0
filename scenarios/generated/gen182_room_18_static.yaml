name: gen182_room_18_static
map: ../../maps/generated/room_18.yaml
start: [7.025, 8.325, -3.1124]
goal: [4.025, 1.875]
robot: {radius: 0.15}
timeout: 100.0
seed: 182
