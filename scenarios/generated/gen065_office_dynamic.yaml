name: gen065_office_dynamic
map: ../../maps/office.yaml
start: [20.525, 9.325, -1.3481]
goal: [36.575, 2.075]
robot: {radius: 0.18}
obstacles:
- radius: 0.347
  speed: 0.502
  motion: pingpong
  waypoints:
  - [35.602, 11.766]
  - [38.276, 11.719]
- radius: 0.218
  speed: 0.256
  motion: pingpong
  waypoints:
  - [35.437, 11.098]
  - [37.566, 11.06]
timeout: 190.0
seed: 65
