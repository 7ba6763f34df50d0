name: gen084_office_standing
map: ../../maps/office.yaml
start: [12.675, 22.025, 1.4319]
goal: [17.675, 18.925]
robot: {radius: 0.22}
obstacles:
- radius: 0.252
  waypoints:
  - [14.713, 19.109]
timeout: 100.0
seed: 84
