name: gen017_office_dynamic
map: ../../maps/office.yaml
start: [21.875, 5.525, 2.8034]
goal: [39.525, 2.675]
robot: {radius: 0.22}
obstacles:
- radius: 0.3
  speed: 0.342
  motion: pingpong
  waypoints:
  - [30.96, 13.252]
  - [31.106, 15.367]
- radius: 0.204
  speed: 0.394
  motion: loop
  waypoints:
  - [24.787, 11.635]
  - [22.778, 13.05]
  - [22.098, 12.085]
  - [24.107, 10.67]
timeout: 200.0
seed: 17
