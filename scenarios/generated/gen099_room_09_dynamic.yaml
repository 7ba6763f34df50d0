name: gen099_room_09_dynamic
map: ../../maps/generated/room_09.yaml
start: [3.675, 3.775, 3.0079]
goal: [4.875, 8.725]
robot: {radius: 0.15}
obstacles:
- radius: 0.339
  speed: 0.525
  motion: pingpong
  waypoints:
  - [6.096, 4.95]
  - [4.125, 6.56]
timeout: 90.0
seed: 99
