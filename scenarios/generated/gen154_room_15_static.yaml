name: gen154_room_15_static
map: ../../maps/generated/room_15.yaml
start: [2.325, 3.075, -1.9588]
goal: [6.725, 9.475]
robot: {radius: 0.22}
timeout: 100.0
seed: 154
