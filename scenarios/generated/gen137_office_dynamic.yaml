name: gen137_office_dynamic
map: ../../maps/office.yaml
start: [28.025, 19.825, -2.3564]
goal: [16.775, 4.575]
robot: {radius: 0.15}
obstacles:
- radius: 0.312
  speed: 0.501
  motion: pingpong
  waypoints:
  - [19.449, 13.264]
  - [21.063, 11.649]
- radius: 0.284
  speed: 0.56
  motion: pingpong
  waypoints:
  - [23.866, 17.856]
  - [26.408, 15.852]
timeout: 150.0
seed: 137
