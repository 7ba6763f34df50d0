name: gen139_room_13_dynamic
map: ../../maps/generated/room_13.yaml
start: [8.775, 4.975, 1.9036]
goal: [1.375, 0.425]
robot: {radius: 0.25}
obstacles:
- radius: 0.282
  speed: 0.384
  motion: pingpong
  waypoints:
  - [5.771, 5.456]
  - [6.311, 3.231]
- radius: 0.262
  speed: 0.221
  motion: pingpong
  waypoints:
  - [6.156, 6.618]
  - [6.938, 3.63]
- radius: 0.301
  speed: 0.472
  motion: pingpong
  waypoints:
  - [4.94, 5.979]
  - [5.345, 3.235]
timeout: 110.0
seed: 139
