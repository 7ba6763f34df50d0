name: gen091_room_09_dynamic
map: ../../maps/generated/room_09.yaml
start: [6.725, 2.875, -2.9675]
goal: [0.375, 1.425]
robot: {radius: 0.18}
obstacles:
- radius: 0.29
  speed: 0.536
  motion: pingpong
  waypoints:
  - [0.447, 4.067]
  - [3.702, 0.812]
- radius: 0.308
  speed: 0.289
  motion: pingpong
  waypoints:
  - [1.635, 3.371]
  - [3.51, 1.495]
timeout: 100.0
seed: 91
