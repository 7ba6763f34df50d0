name: gen015_room_01_dynamic
map: ../../maps/generated/room_01.yaml
start: [7.125, 7.825, -2.1192]
goal: [9.225, 2.875]
robot: {radius: 0.22}
obstacles:
- radius: 0.259
  speed: 0.59
  motion: pingpong
  waypoints:
  - [5.857, 0.799]
  - [6.606, 2.573]
timeout: 110.0
seed: 15
