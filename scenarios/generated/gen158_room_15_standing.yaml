name: gen158_room_15_standing
map: ../../maps/generated/room_15.yaml
start: [5.625, 0.475, -1.447]
goal: [1.825, 4.075]
robot: {radius: 0.25}
obstacles:
- radius: 0.456
  waypoints:
  - [3.334, 3.666]
  appear: true
  start_time: 1.3
- radius: 0.311
  waypoints:
  - [5.23, 4.088]
  appear: true
  start_time: 2.7
- radius: 0.214
  waypoints:
  - [3.809, 4.403]
timeout: 90.0
seed: 158
