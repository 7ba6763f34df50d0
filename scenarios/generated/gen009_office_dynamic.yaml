name: gen009_office_dynamic
map: ../../maps/office.yaml
start: [15.225, 26.175, 1.1767]
goal: [36.775, 20.075]
robot: {radius: 0.22}
obstacles:
- radius: 0.251
  speed: 0.382
  motion: pingpong
  waypoints:
  - [31.879, 23.849]
  - [34.361, 25.963]
timeout: 170.0
seed: 9
