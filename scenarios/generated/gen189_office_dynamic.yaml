name: gen189_office_dynamic
map: ../../maps/office.yaml
start: [19.075, 22.075, -0.3228]
goal: [6.625, 24.025]
robot: {radius: 0.18}
obstacles:
- radius: 0.294
  speed: 0.567
  motion: pingpong
  waypoints:
  - [8.908, 17.042]
  - [5.662, 16.951]
timeout: 160.0
seed: 189
