name: gen039_room_03_dynamic
map: ../../maps/generated/room_03.yaml
start: [0.625, 1.225, -0.6531]
goal: [8.975, 8.275]
robot: {radius: 0.15}
obstacles:
- radius: 0.303
  speed: 0.403
  motion: loop
  waypoints:
  - [5.974, 5.476]
  - [3.384, 8.111]
  - [2.837, 7.573]
  - [5.428, 4.939]
timeout: 120.0
seed: 39
