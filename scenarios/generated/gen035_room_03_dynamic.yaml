name: gen035_room_03_dynamic
map: ../../maps/generated/room_03.yaml
start: [4.175, 9.125, 2.6324]
goal: [4.625, 1.725]
robot: {radius: 0.15}
obstacles:
- radius: 0.269
  speed: 0.426
  motion: pingpong
  waypoints:
  - [3.432, 7.519]
  - [5.372, 7.428]
timeout: 100.0
seed: 35
