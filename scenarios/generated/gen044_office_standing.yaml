name: gen044_office_standing
map: ../../maps/office.yaml
start: [12.225, 17.525, -0.2312]
goal: [31.875, 12.275]
robot: {radius: 0.22}
obstacles:
- radius: 0.432
  waypoints:
  - [24.126, 14.036]
  appear: true
  start_time: 9.9
- radius: 0.342
  waypoints:
  - [21.36, 14.8]
  appear: true
  start_time: 3.4
timeout: 150.0
seed: 44
