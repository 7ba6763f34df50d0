name: gen069_office_dynamic
map: ../../maps/office.yaml
start: [6.175, 17.725, -1.0167]
goal: [29.225, 29.525]
robot: {radius: 0.22}
obstacles:
- radius: 0.346
  speed: 0.443
  motion: pingpong
  waypoints:
  - [20.642, 25.467]
  - [19.189, 26.92]
- radius: 0.34
  speed: 0.263
  motion: pingpong
  waypoints:
  - [20.965, 25.648]
  - [19.467, 27.146]
timeout: 190.0
seed: 69
