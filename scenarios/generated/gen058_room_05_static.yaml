name: gen058_room_05_static
map: ../../maps/generated/room_05.yaml
start: [8.775, 4.625, -2.3609]
goal: [0.725, 2.275]
robot: {radius: 0.15}
timeout: 100.0
seed: 58
