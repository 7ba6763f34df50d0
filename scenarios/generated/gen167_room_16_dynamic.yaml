name: gen167_room_16_dynamic
map: ../../maps/generated/room_16.yaml
start: [8.325, 8.875, -1.6547]
goal: [2.175, 6.825]
robot: {radius: 0.18}
obstacles:
- radius: 0.255
  speed: 0.507
  motion: pingpong
  waypoints:
  - [3.864, 8.239]
  - [4.083, 5.793]
- radius: 0.204
  speed: 0.245
  motion: pingpong
  waypoints:
  - [4.23, 9.367]
  - [4.881, 5.97]
- radius: 0.34
  speed: 0.5
  motion: pingpong
  waypoints:
  - [3.55, 8.234]
  - [3.636, 5.581]
timeout: 90.0
seed: 167
