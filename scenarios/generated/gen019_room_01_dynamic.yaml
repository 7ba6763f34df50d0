name: gen019_room_01_dynamic
map: ../../maps/generated/room_01.yaml
start: [8.525, 0.625, 1.2136]
goal: [3.125, 9.275]
robot: {radius: 0.25}
obstacles:
- radius: 0.246
  speed: 0.488
  motion: loop
  waypoints:
  - [2.074, 6.359]
  - [0.38, 6.238]
  - [0.424, 5.637]
  - [2.117, 5.759]
timeout: 130.0
seed: 19
