name: gen091_room_09_dynamic
map: ../../maps/generated/room_09.yaml
start: [7.775, 5.375, -2.4758]
goal: [0.575, 1.025]
robot: {radius: 0.18}
obstacles:
- radius: 0.204
  speed: 0.312
  motion: loop
  waypoints:
  - [1.699, 3.631]
  - [4.086, 1.071]
  - [3.441, 0.469]
  - [1.054, 3.03]
timeout: 110.0
seed: 91
