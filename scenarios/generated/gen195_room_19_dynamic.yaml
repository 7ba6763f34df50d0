name: gen195_room_19_dynamic
map: ../../maps/generated/room_19.yaml
start: [0.475, 7.275, 0.7512]
goal: [7.175, 0.475]
robot: {radius: 0.25}
obstacles:
- radius: 0.277
  speed: 0.357
  motion: pingpong
  waypoints:
  - [5.921, 3.102]
  - [8.414, 4.172]
- radius: 0.247
  speed: 0.425
  motion: pingpong
  waypoints:
  - [5.356, 4.257]
  - [7.157, 6.058]
timeout: 110.0
seed: 195
