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
- radius: 0.277
  speed: 0.326
  motion: loop
  waypoints:
  - [26.247, 11.334]
  - [23.506, 11.158]
  - [23.424, 12.436]
  - [26.165, 12.612]
- radius: 0.35
  speed: 0.271
  motion: pingpong
  waypoints:
  - [26.592, 11.796]
  - [23.693, 11.61]
timeout: 170.0
seed: 185
