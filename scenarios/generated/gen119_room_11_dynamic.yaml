name: gen119_room_11_dynamic
map: ../../maps/generated/room_11.yaml
start: [2.925, 5.525, 3.0105]
goal: [8.775, 8.925]
robot: {radius: 0.25}
obstacles:
- radius: 0.214
  speed: 0.371
  motion: pingpong
  waypoints:
  - [8.541, 6.605]
  - [6.155, 8.725]
timeout: 90.0
seed: 119
