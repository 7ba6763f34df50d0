name: gen031_room_03_dynamic
map: ../../maps/generated/room_03.yaml
start: [6.025, 2.125, -2.5903]
goal: [9.175, 8.625]
robot: {radius: 0.25}
obstacles:
- radius: 0.244
  speed: 0.337
  motion: pingpong
  waypoints:
  - [4.502, 4.59]
  - [5.98, 6.067]
- radius: 0.242
  speed: 0.504
  motion: pingpong
  waypoints:
  - [4.033, 5.448]
  - [5.474, 7.116]
timeout: 140.0
seed: 31
