name: gen093_office_dynamic
map: ../../maps/office.yaml
start: [9.775, 8.275, 2.265]
goal: [20.575, 12.075]
robot: {radius: 0.25}
obstacles:
- radius: 0.213
  speed: 0.436
  motion: loop
  waypoints:
  - [11.44, 12.514]
  - [8.441, 12.134]
  - [8.362, 12.761]
  - [11.361, 13.14]
- radius: 0.303
  speed: 0.46
  motion: pingpong
  waypoints:
  - [15.551, 11.601]
  - [15.551, 15.285]
timeout: 140.0
seed: 93
