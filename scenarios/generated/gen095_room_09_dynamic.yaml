name: gen095_room_09_dynamic
map: ../../maps/generated/room_09.yaml
start: [7.475, 9.275, -1.554]
goal: [3.475, 4.075]
robot: {radius: 0.18}
obstacles:
- radius: 0.204
  speed: 0.438
  motion: pingpong
  waypoints:
  - [3.887, 6.293]
  - [6.221, 4.002]
timeout: 90.0
seed: 95
