name: gen004_office_standing
map: ../../maps/office.yaml
start: [27.825, 29.525, 2.0787]
goal: [22.525, 23.725]
robot: {radius: 0.15}
obstacles:
- radius: 0.399
  waypoints:
  - [26.496, 28.083]
  appear: true
  start_time: 0.5
- radius: 0.256
  waypoints:
  - [22.913, 25.59]
timeout: 100.0
seed: 4
