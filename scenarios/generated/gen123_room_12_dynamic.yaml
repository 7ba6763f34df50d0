name: gen123_room_12_dynamic
map: ../../maps/generated/room_12.yaml
start: [6.825, 8.875, -1.2996]
goal: [2.625, 2.275]
robot: {radius: 0.25}
obstacles:
- radius: 0.349
  speed: 0.359
  motion: pingpong
  waypoints:
  - [0.713, 4.818]
  - [4.027, 4.818]
timeout: 100.0
seed: 123
