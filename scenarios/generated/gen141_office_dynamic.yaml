name: gen141_office_dynamic
map: ../../maps/office.yaml
start: [27.625, 28.025, -0.7214]
goal: [0.425, 28.125]
robot: {radius: 0.22}
obstacles:
- radius: 0.237
  speed: 0.532
  motion: pingpong
  waypoints:
  - [3.921, 19.976]
  - [1.528, 19.891]
timeout: 250.0
seed: 141
