name: gen062_room_06_standing
map: ../../maps/generated/room_06.yaml
start: [8.475, 2.325, 1.0882]
goal: [0.825, 3.025]
robot: {radius: 0.22}
obstacles:
- radius: 0.45
  waypoints:
  - [6.56, 2.071]
  appear: true
  start_time: 0.8
timeout: 100.0
seed: 62
