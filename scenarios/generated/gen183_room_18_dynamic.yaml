name: gen183_room_18_dynamic
map: ../../maps/generated/room_18.yaml
start: [8.225, 2.975, 1.9499]
goal: [6.725, 9.475]
robot: {radius: 0.25}
obstacles:
- radius: 0.343
  speed: 0.459
  motion: pingpong
  waypoints:
  - [9.439, 7.873]
  - [5.575, 7.094]
timeout: 90.0
seed: 183
