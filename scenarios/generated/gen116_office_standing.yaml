name: gen116_office_standing
map: ../../maps/office.yaml
start: [30.375, 14.475, -2.4052]
goal: [15.675, 9.525]
robot: {radius: 0.15}
obstacles:
- radius: 0.266
  waypoints:
  - [24.61, 13.715]
timeout: 140.0
seed: 116
