name: gen177_office_dynamic
map: ../../maps/office.yaml
start: [18.875, 18.625, -3.0063]
goal: [27.375, 3.175]
robot: {radius: 0.25}
obstacles:
- radius: 0.286
  speed: 0.468
  motion: pingpong
  waypoints:
  - [24.491, 10.719]
  - [26.427, 12.655]
timeout: 140.0
seed: 177
