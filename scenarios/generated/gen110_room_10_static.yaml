name: gen110_room_10_static
map: ../../maps/generated/room_10.yaml
start: [8.375, 9.625, 1.5073]
goal: [4.775, 5.525]
robot: {radius: 0.18}
timeout: 90.0
seed: 110
