name: gen197_office_dynamic
map: ../../maps/office.yaml
start: [23.575, 4.325, 0.007]
goal: [30.525, 22.075]
robot: {radius: 0.25}
obstacles:
- radius: 0.336
  speed: 0.54
  motion: pingpong
  waypoints:
  - [25.832, 10.933]
  - [23.268, 10.933]
timeout: 170.0
seed: 197
