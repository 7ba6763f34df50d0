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
- radius: 0.274
  speed: 0.201
  motion: pingpong
  waypoints:
  - [6.381, 9.548]
  - [5.451, 8.023]
- radius: 0.338
  speed: 0.233
  motion: pingpong
  waypoints:
  - [8.492, 8.203]
  - [7.061, 6.801]
timeout: 90.0
seed: 151
