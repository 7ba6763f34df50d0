name: gen057_office_dynamic
map: ../../maps/office.yaml
start: [37.925, 3.675, 1.8628]
goal: [4.725, 3.575]
robot: {radius: 0.22}
obstacles:
- radius: 0.306
  speed: 0.296
  motion: pingpong
  waypoints:
  - [19.044, 15.439]
  - [19.13, 11.841]
timeout: 290.0
seed: 57
