name: gen070_room_06_standing
map: ../../maps/generated/room_06.yaml
start: [5.225, 2.625, -2.5515]
goal: [7.225, 9.025]
robot: {radius: 0.15}
obstacles:
- radius: 0.45
  waypoints:
  - [6.938, 6.427]
  appear: true
  start_time: 2.8
- radius: 0.373
  waypoints:
  - [5.962, 4.023]
  appear: true
  start_time: 0.3
timeout: 100.0
seed: 70
