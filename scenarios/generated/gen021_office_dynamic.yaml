name: gen021_office_dynamic
map: ../../maps/office.yaml
start: [22.975, 5.025, -2.2545]
goal: [22.125, 21.175]
robot: {radius: 0.15}
obstacles:
- radius: 0.237
  speed: 0.349
  motion: pingpong
  waypoints:
  - [26.121, 19.139]
  - [23.141, 17.063]
- radius: 0.314
  speed: 0.585
  motion: pingpong
  waypoints:
  - [26.54, 10.721]
  - [22.701, 10.721]
timeout: 140.0
seed: 21
