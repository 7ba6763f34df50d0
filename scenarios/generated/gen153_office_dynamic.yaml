name: gen153_office_dynamic
map: ../../maps/office.yaml
start: [14.475, 18.325, 0.3477]
goal: [23.025, 2.225]
robot: {radius: 0.15}
obstacles:
- radius: 0.336
  speed: 0.383
  motion: loop
  waypoints:
  - [17.138, 13.976]
  - [18.265, 15.305]
  - [17.43, 16.012]
  - [16.304, 14.683]
timeout: 140.0
seed: 153
