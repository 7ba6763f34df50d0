name: gen150_room_14_standing
map: ../../maps/generated/room_14.yaml
start: [0.625, 9.175, -1.8231]
goal: [5.925, 7.275]
robot: {radius: 0.25}
obstacles:
- radius: 0.303
  waypoints:
  - [4.902, 8.86]
  appear: true
  start_time: 2.6
- radius: 0.376
  waypoints:
  - [3.002, 9.475]
  appear: true
  start_time: 0.9
timeout: 90.0
seed: 150
