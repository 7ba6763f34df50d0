name: gen037_office_dynamic
map: ../../maps/office.yaml
start: [9.775, 29.575, -3.044]
goal: [8.925, 12.075]
robot: {radius: 0.18}
obstacles:
- radius: 0.347
  speed: 0.359
  motion: pingpong
  waypoints:
  - [7.023, 17.538]
  - [9.593, 17.411]
timeout: 140.0
seed: 37
