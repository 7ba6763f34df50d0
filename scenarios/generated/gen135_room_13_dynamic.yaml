name: gen135_room_13_dynamic
map: ../../maps/generated/room_13.yaml
start: [8.175, 7.775, 1.2483]
goal: [1.975, 1.925]
robot: {radius: 0.25}
obstacles:
- radius: 0.248
  speed: 0.526
  motion: loop
  waypoints:
  - [5.057, 7.016]
  - [7.716, 4.15]
  - [8.251, 4.647]
  - [5.593, 7.513]
- radius: 0.346
  speed: 0.563
  motion: pingpong
  waypoints:
  - [5.316, 6.38]
  - [6.849, 4.731]
timeout: 100.0
seed: 135
