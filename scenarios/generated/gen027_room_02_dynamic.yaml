name: gen027_room_02_dynamic
map: ../../maps/generated/room_02.yaml
start: [8.775, 7.325, 2.1308]
goal: [1.175, 3.325]
robot: {radius: 0.18}
obstacles:
- radius: 0.212
  speed: 0.56
  motion: pingpong
  waypoints:
  - [4.706, 7.246]
  - [6.151, 6.007]
timeout: 100.0
seed: 27
