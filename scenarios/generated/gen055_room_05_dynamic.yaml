name: gen055_room_05_dynamic
map: ../../maps/generated/room_05.yaml
start: [0.375, 6.525, 0.8573]
goal: [3.925, 2.475]
robot: {radius: 0.18}
obstacles:
- radius: 0.247
  speed: 0.372
  motion: pingpong
  waypoints:
  - [1.707, 1.797]
  - [2.976, 3.656]
timeout: 90.0
seed: 55
