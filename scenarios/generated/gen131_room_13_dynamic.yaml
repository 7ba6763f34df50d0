name: gen131_room_13_dynamic
map: ../../maps/generated/room_13.yaml
start: [3.775, 8.525, -0.6525]
goal: [6.875, 4.175]
robot: {radius: 0.18}
obstacles:
- radius: 0.273
  speed: 0.332
  motion: pingpong
  waypoints:
  - [5.191, 4.62]
  - [6.965, 5.884]
- radius: 0.289
  speed: 0.202
  motion: pingpong
  waypoints:
  - [4.283, 5.532]
  - [6.153, 6.865]
timeout: 90.0
seed: 131
