name: gen062_room_06_static
map: ../../maps/generated/room_06.yaml
start: [8.475, 2.325, 1.0882]
goal: [0.825, 3.025]
robot: {radius: 0.22}
timeout: 100.0
seed: 62
