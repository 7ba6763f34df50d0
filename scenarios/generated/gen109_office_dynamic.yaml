name: gen109_office_dynamic
map: ../../maps/office.yaml
start: [22.075, 12.575, -1.1953]
goal: [39.725, 17.675]
robot: {radius: 0.18}
obstacles:
- radius: 0.306
  speed: 0.284
  motion: pingpong
  waypoints:
  - [36.533, 15.308]
  - [34.007, 17.983]
- radius: 0.245
  speed: 0.537
  motion: pingpong
  waypoints:
  - [26.972, 14.427]
  - [25.158, 17.101]
timeout: 140.0
seed: 109
