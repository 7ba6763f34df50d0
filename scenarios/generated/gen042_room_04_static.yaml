name: gen042_room_04_static
map: ../../maps/generated/room_04.yaml
start: [2.025, 6.775, -0.9228]
goal: [7.475, 1.375]
robot: {radius: 0.25}
timeout: 110.0
seed: 42
