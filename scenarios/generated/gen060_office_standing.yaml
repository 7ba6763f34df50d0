name: gen060_office_standing
map: ../../maps/office.yaml
start: [37.225, 16.825, 2.5799]
goal: [2.775, 27.525]
robot: {radius: 0.15}
obstacles:
- radius: 0.47
  waypoints:
  - [6.003, 15.334]
timeout: 250.0
seed: 60
