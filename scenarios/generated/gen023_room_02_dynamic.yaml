name: gen023_room_02_dynamic
map: ../../maps/generated/room_02.yaml
start: [1.225, 6.175, -2.2941]
goal: [9.375, 0.925]
robot: {radius: 0.18}
obstacles:
- radius: 0.201
  speed: 0.383
  motion: pingpong
  waypoints:
  - [2.133, 3.59]
  - [3.423, 5.323]
timeout: 110.0
seed: 23
