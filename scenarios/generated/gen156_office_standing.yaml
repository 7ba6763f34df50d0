name: gen156_office_standing
map: ../../maps/office.yaml
start: [31.275, 26.575, 0.0181]
goal: [3.125, 13.275]
robot: {radius: 0.22}
obstacles:
- radius: 0.269
  waypoints:
  - [17.475, 21.919]
- radius: 0.485
  waypoints:
  - [15.776, 17.155]
  appear: true
  start_time: 13.4
timeout: 210.0
seed: 156
