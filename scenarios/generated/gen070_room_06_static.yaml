name: gen070_room_06_static
map: ../../maps/generated/room_06.yaml
start: [5.225, 2.625, -2.5515]
goal: [7.225, 9.025]
robot: {radius: 0.15}
timeout: 100.0
seed: 70
