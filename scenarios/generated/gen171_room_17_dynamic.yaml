name: gen171_room_17_dynamic
map: ../../maps/generated/room_17.yaml
start: [5.925, 8.925, -1.0914]
goal: [2.875, 3.825]
robot: {radius: 0.22}
obstacles:
- radius: 0.267
  speed: 0.592
  motion: pingpong
  waypoints:
  - [7.42, 4.002]
  - [8.879, 2.209]
- radius: 0.304
  speed: 0.5
  motion: pingpong
  waypoints:
  - [7.03, 3.37]
  - [8.561, 1.489]
timeout: 120.0
seed: 171
