name: gen193_office_dynamic
map: ../../maps/office.yaml
start: [3.125, 7.275, -1.9437]
goal: [32.525, 18.225]
robot: {radius: 0.15}
obstacles:
- radius: 0.239
  speed: 0.452
  motion: pingpong
  waypoints:
  - [19.359, 13.994]
  - [19.303, 16.972]
timeout: 230.0
seed: 193
