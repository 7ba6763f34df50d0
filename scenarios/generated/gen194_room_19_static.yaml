name: gen194_room_19_static
map: ../../maps/generated/room_19.yaml
start: [4.275, 8.425, -1.3045]
goal: [0.375, 4.725]
robot: {radius: 0.18}
timeout: 90.0
seed: 194
