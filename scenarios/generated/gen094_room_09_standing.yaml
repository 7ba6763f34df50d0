name: gen094_room_09_standing
map: ../../maps/generated/room_09.yaml
start: [7.625, 3.575, 1.3897]
goal: [3.925, 8.275]
robot: {radius: 0.22}
obstacles:
- radius: 0.485
  waypoints:
  - [6.452, 7.103]
- radius: 0.26
  waypoints:
  - [7.644, 6.579]
  appear: true
  start_time: 1.8
timeout: 90.0
seed: 94
