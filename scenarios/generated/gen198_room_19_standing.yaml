name: gen198_room_19_standing
map: ../../maps/generated/room_19.yaml
start: [1.325, 5.975, -2.9355]
goal: [6.575, 4.175]
robot: {radius: 0.25}
obstacles:
- radius: 0.468
  waypoints:
  - [3.214, 4.834]
- radius: 0.233
  waypoints:
  - [5.608, 5.839]
  appear: true
  start_time: 2.2
timeout: 90.0
seed: 198
