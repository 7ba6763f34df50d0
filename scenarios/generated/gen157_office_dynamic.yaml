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
- radius: 0.24
  speed: 0.376
  motion: loop
  waypoints:
  - [26.08, 27.338]
  - [26.08, 29.461]
  - [25.022, 29.461]
  - [25.022, 27.338]
timeout: 200.0
seed: 157
