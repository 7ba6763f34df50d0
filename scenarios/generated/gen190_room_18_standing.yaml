name: gen190_room_18_standing
map: ../../maps/generated/room_18.yaml
start: [8.725, 8.925, 2.4763]
goal: [1.325, 4.225]
robot: {radius: 0.25}
obstacles:
- radius: 0.477
  waypoints:
  - [7.157, 7.185]
  appear: true
  start_time: 0.7
timeout: 100.0
seed: 190
