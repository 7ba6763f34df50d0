name: gen097_office_dynamic
map: ../../maps/office.yaml
start: [29.875, 2.325, 0.9456]
goal: [37.125, 18.375]
robot: {radius: 0.22}
obstacles:
- radius: 0.21
  speed: 0.373
  motion: pingpong
  waypoints:
  - [33.463, 8.228]
  - [29.891, 8.729]
- radius: 0.326
  speed: 0.283
  motion: pingpong
  waypoints:
  - [33.381, 11.767]
  - [30.899, 11.419]
timeout: 140.0
seed: 97
