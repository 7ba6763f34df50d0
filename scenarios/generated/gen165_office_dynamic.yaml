name: gen165_office_dynamic
map: ../../maps/office.yaml
start: [32.875, 6.925, 2.7784]
goal: [1.125, 14.725]
robot: {radius: 0.15}
obstacles:
- radius: 0.267
  speed: 0.218
  motion: pingpong
  waypoints:
  - [19.095, 16.492]
  - [19.095, 12.684]
- radius: 0.242
  speed: 0.346
  motion: pingpong
  waypoints:
  - [9.05, 15.398]
  - [9.004, 12.772]
- radius: 0.254
  speed: 0.221
  motion: pingpong
  waypoints:
  - [20.637, 15.382]
  - [20.637, 12.635]
timeout: 210.0
seed: 165
