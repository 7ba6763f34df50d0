name: gen046_room_04_static
map: ../../maps/generated/room_04.yaml
start: [1.175, 0.525, -1.9342]
goal: [2.425, 7.025]
robot: {radius: 0.15}
timeout: 90.0
seed: 46
