name: gen173_office_dynamic
map: ../../maps/office.yaml
start: [18.925, 13.725, 1.1772]
goal: [12.175, 24.325]
robot: {radius: 0.15}
obstacles:
- radius: 0.2
  speed: 0.418
  motion: pingpong
  waypoints:
  - [17.375, 16.094]
  - [15.817, 14.167]
timeout: 120.0
seed: 173
