name: gen006_room_00_standing
map: ../../maps/generated/room_00.yaml
start: [4.675, 2.975, 1.7736]
goal: [1.225, 7.725]
robot: {radius: 0.18}
obstacles:
- radius: 0.346
  waypoints:
  - [3.122, 7.174]
  appear: true
  start_time: 3.2
- radius: 0.262
  waypoints:
  - [3.466, 5.381]
timeout: 90.0
seed: 6
