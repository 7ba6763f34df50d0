name: gen135_room_13_dynamic
map: ../../maps/generated/room_13.yaml
start: [5.175, 8.425, -2.2439]
goal: [4.375, 1.475]
robot: {radius: 0.18}
obstacles:
- radius: 0.322
  speed: 0.555
  motion: pingpong
  waypoints:
  - [3.328, 4.762]
  - [5.097, 4.199]
timeout: 90.0
seed: 135
