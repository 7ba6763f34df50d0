name: gen014_room_01_standing
map: ../../maps/generated/room_01.yaml
start: [7.225, 4.175, -3.1105]
goal: [1.175, 4.975]
robot: {radius: 0.25}
obstacles:
- radius: 0.25
  waypoints:
  - [2.104, 1.934]
  appear: true
  start_time: 2.0
timeout: 110.0
seed: 14
