name: gen129_office_dynamic
map: ../../maps/office.yaml
start: [0.475, 1.875, -3.1359]
goal: [3.875, 24.425]
robot: {radius: 0.15}
obstacles:
- radius: 0.247
  speed: 0.33
  motion: loop
  waypoints:
  - [4.545, 13.903]
  - [1.898, 13.861]
  - [1.888, 14.491]
  - [4.534, 14.533]
- radius: 0.321
  speed: 0.211
  motion: pingpong
  waypoints:
  - [4.424, 19.921]
  - [1.293, 19.921]
timeout: 160.0
seed: 129
