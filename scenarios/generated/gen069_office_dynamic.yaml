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
- radius: 0.326
  speed: 0.381
  motion: pingpong
  waypoints:
  - [17.188, 17.031]
  - [15.248, 18.971]
timeout: 190.0
seed: 69
