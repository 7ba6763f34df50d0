name: gen161_office_dynamic
map: ../../maps/office.yaml
start: [20.025, 7.175, -1.8675]
goal: [35.325, 14.625]
robot: {radius: 0.25}
obstacles:
- radius: 0.295
  speed: 0.399
  motion: pingpong
  waypoints:
  - [24.545, 13.615]
  - [24.545, 16.123]
- radius: 0.266
  speed: 0.34
  motion: pingpong
  waypoints:
  - [30.927, 12.097]
  - [30.852, 16.089]
timeout: 150.0
seed: 161
