name: gen173_office_dynamic
map: ../../maps/office.yaml
start: [9.925, 17.825, -0.0471]
goal: [11.825, 25.025]
robot: {radius: 0.18}
obstacles:
- radius: 0.343
  speed: 0.31
  motion: pingpong
  waypoints:
  - [15.368, 19.106]
  - [13.487, 17.224]
timeout: 140.0
seed: 173
