name: gen079_room_07_dynamic
map: ../../maps/generated/room_07.yaml
start: [7.575, 2.925, 2.8745]
goal: [0.625, 3.575]
robot: {radius: 0.15}
obstacles:
- radius: 0.251
  speed: 0.596
  motion: pingpong
  waypoints:
  - [1.639, 5.734]
  - [3.598, 3.711]
timeout: 100.0
seed: 79
