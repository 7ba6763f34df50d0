name: gen155_room_15_dynamic
map: ../../maps/generated/room_15.yaml
start: [1.175, 5.675, -1.9261]
goal: [8.075, 5.275]
robot: {radius: 0.22}
obstacles:
- radius: 0.216
  speed: 0.389
  motion: pingpong
  waypoints:
  - [5.036, 3.392]
  - [4.916, 5.848]
timeout: 100.0
seed: 155
