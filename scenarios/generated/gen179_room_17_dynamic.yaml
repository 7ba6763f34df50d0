name: gen179_room_17_dynamic
map: ../../maps/generated/room_17.yaml
start: [1.175, 6.675, 0.2548]
goal: [7.275, 1.575]
robot: {radius: 0.25}
obstacles:
- radius: 0.21
  speed: 0.254
  motion: loop
  waypoints:
  - [5.081, 5.704]
  - [4.553, 9.599]
  - [3.873, 9.507]
  - [4.401, 5.612]
- radius: 0.212
  speed: 0.423
  motion: pingpong
  waypoints:
  - [5.888, 6.328]
  - [5.525, 9.187]
timeout: 120.0
seed: 179
