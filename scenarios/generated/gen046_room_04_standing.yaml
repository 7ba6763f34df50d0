name: gen046_room_04_standing
map: ../../maps/generated/room_04.yaml
start: [1.175, 0.525, -1.9342]
goal: [2.425, 7.025]
robot: {radius: 0.15}
obstacles:
- radius: 0.499
  waypoints:
  - [0.752, 3.575]
  appear: true
  start_time: 1.2
timeout: 90.0
seed: 46
