name: gen005_office_dynamic
map: ../../maps/office.yaml
start: [34.775, 28.625, 1.532]
goal: [34.525, 4.675]
robot: {radius: 0.25}
obstacles:
- radius: 0.277
  speed: 0.239
  motion: pingpong
  waypoints:
  - [33.023, 19.39]
  - [36.375, 19.39]
timeout: 160.0
seed: 5
