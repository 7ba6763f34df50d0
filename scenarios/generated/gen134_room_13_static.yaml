name: gen134_room_13_static
map: ../../maps/generated/room_13.yaml
start: [2.525, 7.075, 0.9528]
goal: [9.375, 7.725]
robot: {radius: 0.22}
timeout: 90.0
seed: 134
