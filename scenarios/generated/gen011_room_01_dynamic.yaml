name: gen011_room_01_dynamic
map: ../../maps/generated/room_01.yaml
start: [1.675, 7.625, 0.2885]
goal: [1.675, 2.225]
robot: {radius: 0.25}
obstacles:
- radius: 0.238
  speed: 0.325
  motion: pingpong
  waypoints:
  - [0.492, 5.754]
  - [2.417, 5.926]
timeout: 90.0
seed: 11
