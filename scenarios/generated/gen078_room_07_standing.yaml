name: gen078_room_07_standing
map: ../../maps/generated/room_07.yaml
start: [5.475, 0.875, 0.5412]
goal: [1.875, 4.925]
robot: {radius: 0.22}
obstacles:
- radius: 0.347
  waypoints:
  - [4.283, 6.871]
  appear: true
  start_time: 5.5
- radius: 0.276
  waypoints:
  - [4.795, 2.974]
- radius: 0.412
  waypoints:
  - [4.773, 4.688]
timeout: 100.0
seed: 78
