name: gen030_room_02_standing
map: ../../maps/generated/room_02.yaml
start: [8.375, 7.825, 2.8291]
goal: [0.575, 0.475]
robot: {radius: 0.15}
obstacles:
- radius: 0.364
  waypoints:
  - [2.082, 3.252]
  appear: true
  start_time: 4.3
- radius: 0.248
  waypoints:
  - [2.532, 4.522]
timeout: 110.0
seed: 30
