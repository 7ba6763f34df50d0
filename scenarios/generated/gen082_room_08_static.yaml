name: gen082_room_08_static
map: ../../maps/generated/room_08.yaml
start: [6.325, 8.925, 3.1073]
goal: [1.425, 3.025]
robot: {radius: 0.25}
timeout: 110.0
seed: 82
