name: gen038_room_03_standing
map: ../../maps/generated/room_03.yaml
start: [1.725, 4.625, 2.2306]
goal: [9.325, 9.375]
robot: {radius: 0.22}
obstacles:
- radius: 0.247
  waypoints:
  - [3.715, 6.439]
  appear: true
  start_time: 1.9
- radius: 0.272
  waypoints:
  - [8.649, 4.595]
  appear: true
  start_time: 4.6
timeout: 120.0
seed: 38
