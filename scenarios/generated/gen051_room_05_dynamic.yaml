name: gen051_room_05_dynamic
map: ../../maps/generated/room_05.yaml
start: [1.875, 7.725, 0.0756]
goal: [7.225, 1.625]
robot: {radius: 0.18}
obstacles:
- radius: 0.238
  speed: 0.448
  motion: pingpong
  waypoints:
  - [3.919, 4.141]
  - [6.058, 5.143]
timeout: 100.0
seed: 51
