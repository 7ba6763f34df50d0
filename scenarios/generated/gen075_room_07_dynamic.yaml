name: gen075_room_07_dynamic
map: ../../maps/generated/room_07.yaml
start: [6.825, 4.025, 1.5702]
goal: [2.625, 7.075]
robot: {radius: 0.22}
obstacles:
- radius: 0.322
  speed: 0.563
  motion: pingpong
  waypoints:
  - [6.635, 6.072]
  - [4.541, 4.017]
- radius: 0.206
  speed: 0.21
  motion: pingpong
  waypoints:
  - [5.982, 6.939]
  - [4.338, 5.325]
timeout: 90.0
seed: 75
