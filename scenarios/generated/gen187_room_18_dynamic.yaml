name: gen187_room_18_dynamic
map: ../../maps/generated/room_18.yaml
start: [9.475, 9.125, 0.186]
goal: [4.025, 1.625]
robot: {radius: 0.15}
obstacles:
- radius: 0.211
  speed: 0.403
  motion: pingpong
  waypoints:
  - [6.49, 7.735]
  - [7.923, 6.072]
- radius: 0.222
  speed: 0.281
  motion: loop
  waypoints:
  - [6.791, 8.62]
  - [8.391, 6.765]
  - [9.207, 7.469]
  - [7.607, 9.324]
timeout: 100.0
seed: 187
