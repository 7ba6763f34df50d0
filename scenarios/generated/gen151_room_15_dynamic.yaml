name: gen151_room_15_dynamic
map: ../../maps/generated/room_15.yaml
start: [9.425, 5.925, -2.1135]
goal: [4.675, 9.575]
robot: {radius: 0.22}
obstacles:
- radius: 0.261
  speed: 0.354
  motion: pingpong
  waypoints:
  - [7.969, 8.81]
  - [6.048, 6.929]
- radius: 0.256
  speed: 0.359
  motion: pingpong
  waypoints:
  - [8.146, 8.847]
  - [6.083, 6.827]
- radius: 0.262
  speed: 0.471
  motion: pingpong
  waypoints:
  - [7.848, 8.728]
  - [5.727, 6.651]
timeout: 90.0
seed: 151
