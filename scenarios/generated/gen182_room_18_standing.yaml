name: gen182_room_18_standing
map: ../../maps/generated/room_18.yaml
start: [7.025, 8.325, -3.1124]
goal: [4.025, 1.875]
robot: {radius: 0.15}
obstacles:
- radius: 0.213
  waypoints:
  - [5.232, 5.651]
- radius: 0.303
  waypoints:
  - [5.052, 4.012]
- radius: 0.373
  waypoints:
  - [5.761, 6.326]
  appear: true
  start_time: 0.7
timeout: 100.0
seed: 182
