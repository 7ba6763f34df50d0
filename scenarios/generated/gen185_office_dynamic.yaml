name: gen185_office_dynamic
map: ../../maps/office.yaml
start: [26.075, 4.375, -2.0665]
goal: [35.625, 8.875]
robot: {radius: 0.22}
obstacles:
- radius: 0.217
  speed: 0.373
  motion: loop
  waypoints:
  - [26.636, 11.388]
  - [23.461, 11.184]
  - [23.396, 12.189]
  - [26.572, 12.393]
- radius: 0.291
  speed: 0.286
  motion: pingpong
  waypoints:
  - [25.81, 10.551]
  - [22.405, 10.332]
- radius: 0.217
  speed: 0.396
  motion: pingpong
  waypoints:
  - [25.835, 12.951]
  - [23.354, 12.792]
timeout: 170.0
seed: 185
