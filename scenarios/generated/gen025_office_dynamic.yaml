name: gen025_office_dynamic
map: ../../maps/office.yaml
start: [27.525, 3.925, -2.2014]
goal: [4.775, 7.675]
robot: {radius: 0.15}
obstacles:
- radius: 0.212
  speed: 0.332
  motion: loop
  waypoints:
  - [16.087, 10.849]
  - [13.508, 10.849]
  - [13.508, 12.034]
  - [16.087, 12.034]
timeout: 220.0
seed: 25
