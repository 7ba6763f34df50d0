name: gen068_office_standing
map: ../../maps/office.yaml
start: [32.975, 28.475, -0.3191]
goal: [8.975, 23.475]
robot: {radius: 0.18}
obstacles:
- radius: 0.27
  waypoints:
  - [18.759, 24.436]
timeout: 220.0
seed: 68
