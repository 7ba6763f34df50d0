name: gen163_room_16_dynamic
map: ../../maps/generated/room_16.yaml
start: [7.025, 8.325, 2.2828]
goal: [4.525, 1.225]
robot: {radius: 0.25}
obstacles:
- radius: 0.257
  speed: 0.372
  motion: pingpong
  waypoints:
  - [4.311, 6.123]
  - [6.615, 5.855]
- radius: 0.299
  speed: 0.333
  motion: pingpong
  waypoints:
  - [4.364, 5.919]
  - [7.799, 5.704]
- radius: 0.325
  speed: 0.382
  motion: pingpong
  waypoints:
  - [3.748, 6.028]
  - [6.535, 5.803]
timeout: 100.0
seed: 163
