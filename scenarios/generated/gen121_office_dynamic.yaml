name: gen121_office_dynamic
map: ../../maps/office.yaml
start: [28.775, 28.975, -1.3323]
goal: [24.275, 13.275]
robot: {radius: 0.15}
obstacles:
- radius: 0.249
  speed: 0.414
  motion: pingpong
  waypoints:
  - [24.452, 19.149]
  - [27.769, 16.883]
- radius: 0.235
  speed: 0.275
  motion: pingpong
  waypoints:
  - [25.795, 20.085]
  - [29.082, 17.651]
timeout: 130.0
seed: 121
