name: gen172_office_standing
map: ../../maps/office.yaml
start: [3.575, 14.325, -0.5488]
goal: [25.425, 17.475]
robot: {radius: 0.18}
obstacles:
- radius: 0.409
  waypoints:
  - [16.343, 15.487]
  appear: true
  start_time: 12.4
- radius: 0.205
  waypoints:
  - [12.399, 15.369]
  appear: true
  start_time: 8.3
timeout: 160.0
seed: 172
