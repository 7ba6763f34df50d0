name: gen124_office_standing
map: ../../maps/office.yaml
start: [17.325, 7.775, -0.7575]
goal: [25.275, 4.075]
robot: {radius: 0.22}
obstacles:
- radius: 0.312
  waypoints:
  - [19.381, 4.358]
- radius: 0.341
  waypoints:
  - [17.909, 5.569]
  appear: true
  start_time: 0.7
timeout: 100.0
seed: 124
