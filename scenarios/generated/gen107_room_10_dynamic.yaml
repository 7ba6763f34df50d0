name: gen107_room_10_dynamic
map: ../../maps/generated/room_10.yaml
start: [5.625, 1.675, 1.1377]
goal: [6.325, 7.675]
robot: {radius: 0.18}
obstacles:
- radius: 0.284
  speed: 0.327
  motion: pingpong
  waypoints:
  - [8.409, 5.93]
  - [4.564, 5.93]
timeout: 100.0
seed: 107
