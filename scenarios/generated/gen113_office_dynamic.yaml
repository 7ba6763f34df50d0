name: gen113_office_dynamic
map: ../../maps/office.yaml
start: [8.075, 22.525, 2.0867]
goal: [26.175, 15.975]
robot: {radius: 0.25}
obstacles:
- radius: 0.221
  speed: 0.487
  motion: pingpong
  waypoints:
  - [18.959, 14.321]
  - [18.959, 16.841]
- radius: 0.322
  speed: 0.259
  motion: pingpong
  waypoints:
  - [7.241, 17.278]
  - [9.862, 17.319]
timeout: 160.0
seed: 113
