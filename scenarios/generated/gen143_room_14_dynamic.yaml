name: gen143_room_14_dynamic
map: ../../maps/generated/room_14.yaml
start: [0.525, 8.375, 0.7918]
goal: [5.625, 1.075]
robot: {radius: 0.18}
obstacles:
- radius: 0.337
  speed: 0.396
  motion: pingpong
  waypoints:
  - [4.479, 5.766]
  - [6.464, 7.187]
timeout: 110.0
seed: 143
