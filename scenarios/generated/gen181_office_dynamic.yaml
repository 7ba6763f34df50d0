name: gen181_office_dynamic
map: ../../maps/office.yaml
start: [27.375, 2.775, 2.7151]
goal: [15.375, 8.625]
robot: {radius: 0.15}
obstacles:
- radius: 0.286
  speed: 0.574
  motion: pingpong
  waypoints:
  - [23.061, 4.532]
  - [22.755, 2.617]
timeout: 120.0
seed: 181
