name: gen019_room_01_dynamic
map: ../../maps/generated/room_01.yaml
start: [8.775, 6.525, -1.2432]
goal: [9.325, 0.925]
robot: {radius: 0.22}
obstacles:
- radius: 0.228
  speed: 0.526
  motion: pingpong
  waypoints:
  - [6.248, 5.885]
  - [7.222, 4.395]
timeout: 110.0
seed: 19
