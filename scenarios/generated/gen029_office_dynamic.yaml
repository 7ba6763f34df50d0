name: gen029_office_dynamic
map: ../../maps/office.yaml
start: [2.025, 1.125, 0.3249]
goal: [30.475, 29.475]
robot: {radius: 0.22}
obstacles:
- radius: 0.33
  speed: 0.377
  motion: pingpong
  waypoints:
  - [8.023, 13.95]
  - [7.847, 17.833]
- radius: 0.304
  speed: 0.315
  motion: pingpong
  waypoints:
  - [5.106, 12.822]
  - [1.22, 12.822]
timeout: 260.0
seed: 29
