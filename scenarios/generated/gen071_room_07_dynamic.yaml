name: gen071_room_07_dynamic
map: ../../maps/generated/room_07.yaml
start: [2.975, 3.475, 2.778]
goal: [2.025, 9.475]
robot: {radius: 0.25}
obstacles:
- radius: 0.218
  speed: 0.279
  motion: pingpong
  waypoints:
  - [3.513, 5.344]
  - [1.708, 5.047]
- radius: 0.219
  speed: 0.383
  motion: pingpong
  waypoints:
  - [3.635, 6.305]
  - [1.569, 5.966]
timeout: 90.0
seed: 71
