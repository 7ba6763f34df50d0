name: gen023_room_02_dynamic
map: ../../maps/generated/room_02.yaml
start: [8.525, 2.875, -2.0395]
goal: [0.925, 2.875]
robot: {radius: 0.15}
obstacles:
- radius: 0.278
  speed: 0.48
  motion: loop
  waypoints:
  - [4.922, 5.728]
  - [5.484, 4.216]
  - [6.129, 4.456]
  - [5.567, 5.967]
timeout: 110.0
seed: 23
