name: gen006_room_00_static
map: ../../maps/generated/room_00.yaml
start: [4.675, 2.975, 1.7736]
goal: [1.225, 7.725]
robot: {radius: 0.18}
timeout: 90.0
seed: 6
