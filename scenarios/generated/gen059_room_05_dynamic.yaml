name: gen059_room_05_dynamic
map: ../../maps/generated/room_05.yaml
start: [9.475, 8.675, -0.5066]
goal: [3.975, 1.675]
robot: {radius: 0.15}
obstacles:
- radius: 0.206
  speed: 0.276
  motion: pingpong
  waypoints:
  - [7.081, 8.935]
  - [9.078, 5.584]
- radius: 0.296
  speed: 0.308
  motion: pingpong
  waypoints:
  - [6.61, 9.31]
  - [8.808, 5.621]
timeout: 100.0
seed: 59
