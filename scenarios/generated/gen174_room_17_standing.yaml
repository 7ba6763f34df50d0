name: gen174_room_17_standing
map: ../../maps/generated/room_17.yaml
start: [2.925, 4.175, 2.4236]
goal: [7.975, 1.725]
robot: {radius: 0.22}
obstacles:
- radius: 0.328
  waypoints:
  - [4.814, 2.581]
  appear: true
  start_time: 1.4
- radius: 0.265
  waypoints:
  - [4.988, 1.771]
timeout: 90.0
seed: 174
