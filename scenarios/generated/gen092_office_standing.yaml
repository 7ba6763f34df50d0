name: gen092_office_standing
map: ../../maps/office.yaml
start: [37.525, 27.125, -1.9673]
goal: [30.075, 15.525]
robot: {radius: 0.15}
obstacles:
- radius: 0.408
  waypoints:
  - [34.435, 23.319]
  appear: true
  start_time: 2.1
- radius: 0.255
  waypoints:
  - [34.012, 18.772]
  appear: true
  start_time: 4.4
- radius: 0.204
  waypoints:
  - [35.079, 23.86]
  appear: true
  start_time: 1.8
timeout: 130.0
seed: 92
