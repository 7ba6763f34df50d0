name: gen118_room_11_standing
map: ../../maps/generated/room_11.yaml
start: [1.475, 1.175, -2.3565]
goal: [4.675, 9.075]
robot: {radius: 0.22}
obstacles:
- radius: 0.324
  waypoints:
  - [3.334, 6.167]
  appear: true
  start_time: 2.5
- radius: 0.294
  waypoints:
  - [4.919, 2.624]
timeout: 110.0
seed: 118
