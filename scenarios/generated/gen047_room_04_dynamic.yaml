name: gen047_room_04_dynamic
map: ../../maps/generated/room_04.yaml
start: [4.525, 6.075, 0.3542]
goal: [0.725, 1.375]
robot: {radius: 0.18}
obstacles:
- radius: 0.218
  speed: 0.563
  motion: pingpong
  waypoints:
  - [0.488, 4.182]
  - [2.908, 2.053]
- radius: 0.331
  speed: 0.346
  motion: pingpong
  waypoints:
  - [0.859, 2.987]
  - [2.652, 1.41]
timeout: 90.0
seed: 47
