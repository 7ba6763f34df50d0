name: gen003_room_00_dynamic
map: ../../maps/generated/room_00.yaml
start: [8.825, 5.825, 1.376]
goal: [3.525, 1.525]
robot: {radius: 0.22}
obstacles:
- radius: 0.292
  speed: 0.387
  motion: pingpong
  waypoints:
  - [4.648, 3.468]
  - [8.517, 2.108]
timeout: 100.0
seed: 3
