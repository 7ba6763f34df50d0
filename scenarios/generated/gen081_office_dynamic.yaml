name: gen081_office_dynamic
map: ../../maps/office.yaml
start: [14.925, 12.925, 3.0311]
goal: [24.925, 14.375]
robot: {radius: 0.22}
obstacles:
- radius: 0.274
  speed: 0.429
  motion: pingpong
  waypoints:
  - [18.895, 12.885]
  - [18.895, 15.195]
- radius: 0.238
  speed: 0.468
  motion: pingpong
  waypoints:
  - [21.042, 11.953]
  - [21.042, 15.191]
timeout: 110.0
seed: 81
