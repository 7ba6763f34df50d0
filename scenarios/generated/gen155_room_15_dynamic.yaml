name: gen155_room_15_dynamic
map: ../../maps/generated/room_15.yaml
start: [8.325, 1.925, 0.3631]
goal: [2.075, 9.225]
robot: {radius: 0.25}
obstacles:
- radius: 0.297
  speed: 0.299
  motion: pingpong
  waypoints:
  - [5.831, 6.261]
  - [4.417, 4.866]
timeout: 110.0
seed: 155
