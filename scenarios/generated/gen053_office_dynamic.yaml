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
- radius: 0.303
  speed: 0.207
  motion: pingpong
  waypoints:
  - [19.259, 12.546]
  - [19.259, 15.08]
timeout: 160.0
seed: 53
