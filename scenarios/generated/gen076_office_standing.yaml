name: gen076_office_standing
map: ../../maps/office.yaml
start: [27.875, 19.875, 3.0815]
goal: [14.325, 3.425]
robot: {radius: 0.15}
obstacles:
- radius: 0.358
  waypoints:
  - [24.11, 15.635]
  appear: true
  start_time: 2.0
timeout: 160.0
seed: 76
