name: gen011_room_01_dynamic
map: ../../maps/generated/room_01.yaml
start: [8.425, 8.925, 3.131]
goal: [7.875, 0.775]
robot: {radius: 0.18}
obstacles:
- radius: 0.235
  speed: 0.419
  motion: pingpong
  waypoints:
  - [5.73, 7.816]
  - [8.586, 6.149]
timeout: 110.0
seed: 11
