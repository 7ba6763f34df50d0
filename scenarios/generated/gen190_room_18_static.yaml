name: gen190_room_18_static
map: ../../maps/generated/room_18.yaml
start: [8.725, 8.925, 2.4763]
goal: [1.325, 4.225]
robot: {radius: 0.25}
timeout: 100.0
seed: 190
