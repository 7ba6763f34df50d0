name: gen099_room_09_dynamic
map: ../../maps/generated/room_09.yaml
start: [5.625, 6.675, 1.8076]
goal: [8.525, 0.725]
robot: {radius: 0.15}
obstacles:
- radius: 0.238
  speed: 0.565
  motion: pingpong
  waypoints:
  - [6.339, 2.034]
  - [7.822, 3.966]
timeout: 100.0
seed: 99
