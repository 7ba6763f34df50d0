name: gen157_office_dynamic
map: ../../maps/office.yaml
start: [9.775, 15.525, 2.098]
goal: [36.825, 29.475]
robot: {radius: 0.15}
obstacles:
- radius: 0.245
  speed: 0.239
  motion: pingpong
  waypoints:
  - [25.539, 27.288]
  - [25.539, 29.364]
- radius: 0.272
  speed: 0.394
  motion: loop
  waypoints:
  - [27.291, 26.524]
  - [27.291, 29.665]
  - [27.948, 29.665]
  - [27.948, 26.524]
- radius: 0.286
  speed: 0.255
  motion: pingpong
  waypoints:
  - [17.531, 17.323]
  - [16.021, 18.681]
timeout: 200.0
seed: 157
