name: gen001_office_dynamic
map: ../../maps/office.yaml
start: [27.475, 28.275, 0.5124]
goal: [36.825, 24.725]
robot: {radius: 0.18}
obstacles:
- radius: 0.309
  speed: 0.291
  motion: pingpong
  waypoints:
  - [33.341, 24.021]
  - [34.332, 26.911]
- radius: 0.348
  speed: 0.461
  motion: pingpong
  waypoints:
  - [34.508, 23.51]
  - [34.907, 26.364]
timeout: 110.0
seed: 1
