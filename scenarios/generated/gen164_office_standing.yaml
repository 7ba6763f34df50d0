name: gen164_office_standing
map: ../../maps/office.yaml
start: [11.625, 4.825, -1.4354]
goal: [18.075, 1.025]
robot: {radius: 0.25}
obstacles:
- radius: 0.345
  waypoints:
  - [18.061, 8.257]
timeout: 180.0
seed: 164
