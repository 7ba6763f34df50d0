name: gen122_room_12_static
map: ../../maps/generated/room_12.yaml
start: [5.125, 8.325, 3.1399]
goal: [5.425, 1.125]
robot: {radius: 0.22}
timeout: 90.0
seed: 122
