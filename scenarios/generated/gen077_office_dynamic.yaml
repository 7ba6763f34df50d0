name: gen077_office_dynamic
map: ../../maps/office.yaml
start: [11.925, 3.325, 2.6564]
goal: [35.475, 24.075]
robot: {radius: 0.18}
obstacles:
- radius: 0.219
  speed: 0.347
  motion: pingpong
  waypoints:
  - [10.56, 12.898]
  - [8.013, 12.718]
- radius: 0.324
  speed: 0.326
  motion: pingpong
  waypoints:
  - [19.429, 13.935]
  - [19.429, 17.08]
- radius: 0.243
  speed: 0.421
  motion: pingpong
  waypoints:
  - [12.063, 13.838]
  - [9.933, 15.969]
timeout: 250.0
seed: 77
