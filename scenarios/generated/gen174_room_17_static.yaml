name: gen174_room_17_static
map: ../../maps/generated/room_17.yaml
start: [2.925, 4.175, 2.4236]
goal: [7.975, 1.725]
robot: {radius: 0.22}
timeout: 90.0
seed: 174
