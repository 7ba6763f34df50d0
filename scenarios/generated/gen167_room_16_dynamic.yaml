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
- radius: 0.32
  speed: 0.567
  motion: pingpong
  waypoints:
  - [6.508, 8.949]
  - [7.589, 7.253]
timeout: 90.0
seed: 167
