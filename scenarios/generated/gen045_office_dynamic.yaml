name: gen045_office_dynamic
map: ../../maps/office.yaml
start: [36.525, 25.975, 3.0982]
goal: [7.525, 23.575]
robot: {radius: 0.25}
obstacles:
- radius: 0.297
  speed: 0.328
  motion: loop
  waypoints:
  - [32.322, 17.426]
  - [36.578, 17.426]
  - [36.578, 18.476]
  - [32.322, 18.476]
- radius: 0.237
  speed: 0.496
  motion: pingpong
  waypoints:
  - [25.283, 17.488]
  - [25.283, 14.363]
- radius: 0.317
  speed: 0.596
  motion: pingpong
  waypoints:
  - [21.073, 17.652]
  - [21.073, 15.137]
timeout: 240.0
seed: 45
