name: gen063_room_06_dynamic
map: ../../maps/generated/room_06.yaml
start: [8.725, 4.725, -1.4695]
goal: [0.925, 7.325]
robot: {radius: 0.22}
obstacles:
- radius: 0.247
  speed: 0.274
  motion: pingpong
  waypoints:
  - [4.713, 8.889]
  - [3.672, 5.044]
timeout: 100.0
seed: 63
