name: gen086_room_08_standing
map: ../../maps/generated/room_08.yaml
start: [9.075, 6.175, -0.4993]
goal: [8.425, 0.575]
robot: {radius: 0.18}
obstacles:
- radius: 0.373
  waypoints:
  - [9.244, 4.966]
- radius: 0.226
  waypoints:
  - [9.142, 2.468]
  appear: true
  start_time: 1.8
timeout: 90.0
seed: 86
