name: gen086_room_08_static
map: ../../maps/generated/room_08.yaml
start: [9.075, 6.175, -0.4993]
goal: [8.425, 0.575]
robot: {radius: 0.18}
timeout: 90.0
seed: 86
