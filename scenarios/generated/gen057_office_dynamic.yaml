name: gen057_office_dynamic
map: ../../maps/office.yaml
start: [36.575, 21.375, 2.82]
goal: [29.675, 14.375]
robot: {radius: 0.18}
obstacles:
- radius: 0.294
  speed: 0.316
  motion: pingpong
  waypoints:
  - [33.326, 18.687]
  - [35.233, 18.241]
timeout: 110.0
seed: 57
