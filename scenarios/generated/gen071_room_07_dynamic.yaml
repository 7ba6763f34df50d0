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
- radius: 0.247
  speed: 0.517
  motion: pingpong
  waypoints:
  - [3.511, 5.408]
  - [0.989, 4.993]
timeout: 90.0
seed: 71
