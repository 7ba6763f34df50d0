name: gen041_office_dynamic
map: ../../maps/office.yaml
start: [3.975, 29.625, 2.6571]
goal: [7.225, 20.125]
robot: {radius: 0.18}
obstacles:
- radius: 0.326
  speed: 0.479
  motion: pingpong
  waypoints:
  - [0.37, 19.211]
  - [3.823, 19.211]
- radius: 0.229
  speed: 0.255
  motion: pingpong
  waypoints:
  - [0.49, 22.122]
  - [4.675, 22.122]
- radius: 0.312
  speed: 0.371
  motion: pingpong
  waypoints:
  - [1.591, 25.144]
  - [4.03, 23.764]
timeout: 160.0
seed: 41
