name: gen153_office_dynamic
map: ../../maps/office.yaml
start: [31.425, 27.425, -3.0917]
goal: [18.975, 23.475]
robot: {radius: 0.18}
obstacles:
- radius: 0.254
  speed: 0.432
  motion: pingpong
  waypoints:
  - [22.3, 28.208]
  - [22.424, 26.112]
- radius: 0.25
  speed: 0.283
  motion: pingpong
  waypoints:
  - [28.149, 29.288]
  - [28.308, 26.593]
- radius: 0.209
  speed: 0.559
  motion: pingpong
  waypoints:
  - [22.095, 29.642]
  - [22.33, 25.643]
timeout: 120.0
seed: 153
