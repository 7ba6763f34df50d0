name: gen043_room_04_dynamic
map: ../../maps/generated/room_04.yaml
start: [3.275, 9.225, -1.6808]
goal: [3.275, 1.725]
robot: {radius: 0.15}
obstacles:
- radius: 0.207
  speed: 0.475
  motion: pingpong
  waypoints:
  - [0.867, 7.063]
  - [4.853, 7.063]
timeout: 100.0
seed: 43
