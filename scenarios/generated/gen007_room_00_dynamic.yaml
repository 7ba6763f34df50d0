name: gen007_room_00_dynamic
map: ../../maps/generated/room_00.yaml
start: [7.375, 4.925, 1.409]
goal: [1.325, 2.425]
robot: {radius: 0.22}
obstacles:
- radius: 0.284
  speed: 0.334
  motion: loop
  waypoints:
  - [0.419, 5.539]
  - [2.292, 5.181]
  - [2.481, 6.172]
  - [0.608, 6.531]
- radius: 0.284
  speed: 0.406
  motion: pingpong
  waypoints:
  - [4.582, 7.124]
  - [3.343, 5.637]
timeout: 110.0
seed: 7
