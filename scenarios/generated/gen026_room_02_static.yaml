name: gen026_room_02_static
map: ../../maps/generated/room_02.yaml
start: [1.375, 7.875, -2.2934]
goal: [7.925, 5.875]
robot: {radius: 0.22}
timeout: 90.0
seed: 26
