name: gen191_room_19_dynamic
map: ../../maps/generated/room_19.yaml
start: [4.775, 8.425, -2.7062]
goal: [6.075, 2.775]
robot: {radius: 0.15}
obstacles:
- radius: 0.248
  speed: 0.374
  motion: pingpong
  waypoints:
  - [4.404, 5.397]
  - [7.111, 5.503]
timeout: 90.0
seed: 191
