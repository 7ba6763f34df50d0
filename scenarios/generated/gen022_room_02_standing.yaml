name: gen022_room_02_standing
map: ../../maps/generated/room_02.yaml
start: [1.225, 2.475, 1.3289]
goal: [7.875, 5.425]
robot: {radius: 0.15}
obstacles:
- radius: 0.314
  waypoints:
  - [5.39, 4.996]
  appear: true
  start_time: 4.3
- radius: 0.271
  waypoints:
  - [3.617, 4.363]
  appear: true
  start_time: 1.1
- radius: 0.251
  waypoints:
  - [3.748, 5.335]
  appear: true
  start_time: 1.9
timeout: 100.0
seed: 22
