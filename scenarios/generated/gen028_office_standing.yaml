name: gen028_office_standing
map: ../../maps/office.yaml
start: [26.625, 26.825, 0.6714]
goal: [22.675, 2.475]
robot: {radius: 0.15}
obstacles:
- radius: 0.28
  waypoints:
  - [24.745, 11.315]
- radius: 0.299
  waypoints:
  - [24.309, 15.544]
  appear: true
  start_time: 10.6
timeout: 170.0
seed: 28
