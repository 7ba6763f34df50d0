name: gen075_room_07_dynamic
map: ../../maps/generated/room_07.yaml
start: [8.725, 5.925, -2.7212]
goal: [3.575, 5.525]
robot: {radius: 0.18}
obstacles:
- radius: 0.211
  speed: 0.487
  motion: pingpong
  waypoints:
  - [5.904, 6.804]
  - [4.485, 4.854]
- radius: 0.315
  speed: 0.53
  motion: loop
  waypoints:
  - [6.49, 6.534]
  - [5.18, 4.733]
  - [4.607, 5.15]
  - [5.917, 6.95]
- radius: 0.341
  speed: 0.588
  motion: pingpong
  waypoints:
  - [6.396, 6.769]
  - [4.806, 4.583]
timeout: 100.0
seed: 75
