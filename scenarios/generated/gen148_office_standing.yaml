name: gen148_office_standing
map: ../../maps/office.yaml
start: [0.625, 5.175, -0.6825]
goal: [13.775, 7.075]
robot: {radius: 0.18}
obstacles:
- radius: 0.24
  waypoints:
  - [9.19, 14.049]
  appear: true
  start_time: 10.9
- radius: 0.406
  waypoints:
  - [10.086, 14.065]
  appear: true
  start_time: 7.5
timeout: 180.0
seed: 148
