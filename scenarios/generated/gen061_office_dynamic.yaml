name: gen061_office_dynamic
map: ../../maps/office.yaml
start: [30.475, 24.075, -2.1536]
goal: [13.425, 26.575]
robot: {radius: 0.22}
obstacles:
- radius: 0.281
  speed: 0.45
  motion: pingpong
  waypoints:
  - [26.097, 28.71]
  - [26.233, 26.397]
- radius: 0.326
  speed: 0.496
  motion: loop
  waypoints:
  - [22.968, 29.617]
  - [23.174, 26.111]
  - [22.169, 26.052]
  - [21.963, 29.558]
- radius: 0.301
  speed: 0.421
  motion: pingpong
  waypoints:
  - [28.569, 29.541]
  - [28.768, 26.16]
timeout: 150.0
seed: 61
