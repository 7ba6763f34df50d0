name: gen095_room_09_dynamic
map: ../../maps/generated/room_09.yaml
start: [0.675, 5.825, -1.344]
goal: [9.075, 4.225]
robot: {radius: 0.18}
obstacles:
- radius: 0.28
  speed: 0.367
  motion: pingpong
  waypoints:
  - [3.043, 2.714]
  - [3.996, 5.773]
timeout: 100.0
seed: 95
