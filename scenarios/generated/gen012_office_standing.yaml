name: gen012_office_standing
map: ../../maps/office.yaml
start: [28.525, 24.325, 1.6317]
goal: [11.075, 28.325]
robot: {radius: 0.22}
obstacles:
- radius: 0.419
  waypoints:
  - [12.826, 15.994]
  appear: true
  start_time: 7.5
- radius: 0.337
  waypoints:
  - [22.693, 15.908]
  appear: true
  start_time: 6.3
timeout: 220.0
seed: 12
