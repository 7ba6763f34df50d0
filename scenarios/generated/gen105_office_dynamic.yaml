name: gen105_office_dynamic
map: ../../maps/office.yaml
start: [17.725, 17.325, 2.7637]
goal: [29.425, 11.375]
robot: {radius: 0.22}
obstacles:
- radius: 0.302
  speed: 0.507
  motion: pingpong
  waypoints:
  - [19.322, 12.509]
  - [19.322, 15.703]
timeout: 150.0
seed: 105
