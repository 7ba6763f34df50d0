name: gen111_room_11_dynamic
map: ../../maps/generated/room_11.yaml
start: [9.575, 1.525, -2.2795]
goal: [4.275, 7.175]
robot: {radius: 0.18}
obstacles:
- radius: 0.201
  speed: 0.283
  motion: pingpong
  waypoints:
  - [8.918, 4.384]
  - [7.134, 2.13]
timeout: 100.0
seed: 111
