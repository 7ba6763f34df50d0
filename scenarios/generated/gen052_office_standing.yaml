name: gen052_office_standing
map: ../../maps/office.yaml
start: [25.275, 18.675, -2.9196]
goal: [14.375, 0.725]
robot: {radius: 0.15}
obstacles:
- radius: 0.226
  waypoints:
  - [21.474, 14.228]
  appear: true
  start_time: 4.0
- radius: 0.384
  waypoints:
  - [21.019, 13.445]
timeout: 160.0
seed: 52
