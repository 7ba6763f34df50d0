name: gen134_room_13_standing
map: ../../maps/generated/room_13.yaml
start: [2.525, 7.075, 0.9528]
goal: [9.375, 7.725]
robot: {radius: 0.22}
obstacles:
- radius: 0.346
  waypoints:
  - [4.487, 7.743]
- radius: 0.315
  waypoints:
  - [5.627, 8.315]
  appear: true
  start_time: 1.9
timeout: 90.0
seed: 134
