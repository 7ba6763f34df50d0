name: gen041_office_dynamic
map: ../../maps/office.yaml
start: [30.775, 23.275, -1.964]
goal: [23.375, 29.625]
robot: {radius: 0.15}
obstacles:
- radius: 0.226
  speed: 0.282
  motion: pingpong
  waypoints:
  - [29.52, 29.725]
  - [27.48, 27.011]
timeout: 110.0
seed: 41
