name: gen180_office_standing
map: ../../maps/office.yaml
start: [10.875, 22.975, -0.1848]
goal: [17.425, 13.925]
robot: {radius: 0.25}
obstacles:
- radius: 0.395
  waypoints:
  - [8.414, 19.266]
  appear: true
  start_time: 1.7
- radius: 0.331
  waypoints:
  - [12.099, 14.812]
  appear: true
  start_time: 8.1
- radius: 0.445
  waypoints:
  - [9.074, 15.591]
  appear: true
  start_time: 2.9
timeout: 130.0
seed: 180
