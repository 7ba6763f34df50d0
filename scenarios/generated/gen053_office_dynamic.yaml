name: gen053_office_dynamic
map: ../../maps/office.yaml
start: [5.925, 14.925, 2.8864]
goal: [25.075, 7.675]
robot: {radius: 0.18}
obstacles:
- radius: 0.203
  speed: 0.524
  motion: pingpong
  waypoints:
  - [19.12, 11.881]
  - [19.12, 14.889]
- radius: 0.224
  speed: 0.544
  motion: pingpong
  waypoints:
  - [15.635, 12.365]
  - [15.635, 15.685]
- radius: 0.348
  speed: 0.438
  motion: pingpong
  waypoints:
  - [20.748, 11.515]
  - [20.748, 15.39]
timeout: 160.0
seed: 53
