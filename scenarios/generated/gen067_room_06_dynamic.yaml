name: gen067_room_06_dynamic
map: ../../maps/generated/room_06.yaml
start: [6.925, 9.525, 0.0765]
goal: [5.325, 1.875]
robot: {radius: 0.18}
obstacles:
- radius: 0.345
  speed: 0.246
  motion: pingpong
  waypoints:
  - [6.312, 6.56]
  - [9.162, 5.302]
timeout: 100.0
seed: 67
