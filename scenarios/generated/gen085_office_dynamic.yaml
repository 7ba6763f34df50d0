name: gen085_office_dynamic
map: ../../maps/office.yaml
start: [7.175, 15.375, -2.9751]
goal: [1.775, 10.025]
robot: {radius: 0.22}
obstacles:
- radius: 0.272
  speed: 0.43
  motion: pingpong
  waypoints:
  - [1.515, 12.213]
  - [5.1, 12.213]
timeout: 100.0
seed: 85
