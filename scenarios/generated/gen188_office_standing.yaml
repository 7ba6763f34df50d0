name: gen188_office_standing
map: ../../maps/office.yaml
start: [1.275, 3.575, -1.5312]
goal: [21.825, 9.625]
robot: {radius: 0.18}
obstacles:
- radius: 0.245
  waypoints:
  - [2.852, 12.71]
  appear: true
  start_time: 3.2
- radius: 0.3
  waypoints:
  - [15.751, 14.35]
- radius: 0.452
  waypoints:
  - [20.38, 13.229]
timeout: 210.0
seed: 188
