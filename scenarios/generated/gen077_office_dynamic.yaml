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
- radius: 0.286
  speed: 0.24
  motion: pingpong
  waypoints:
  - [10.408, 12.325]
  - [7.524, 12.121]
timeout: 250.0
seed: 77
