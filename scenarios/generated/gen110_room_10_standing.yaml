name: gen110_room_10_standing
map: ../../maps/generated/room_10.yaml
start: [8.375, 9.625, 1.5073]
goal: [4.775, 5.525]
robot: {radius: 0.18}
obstacles:
- radius: 0.488
  waypoints:
  - [7.843, 8.538]
- radius: 0.454
  waypoints:
  - [4.942, 6.859]
  appear: true
  start_time: 2.7
- radius: 0.294
  waypoints:
  - [5.839, 7.859]
  appear: true
  start_time: 2.2
timeout: 90.0
seed: 110
