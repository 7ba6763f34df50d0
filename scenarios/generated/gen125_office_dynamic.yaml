name: gen125_office_dynamic
map: ../../maps/office.yaml
start: [25.525, 20.025, -1.5167]
goal: [26.325, 5.125]
robot: {radius: 0.22}
obstacles:
- radius: 0.255
  speed: 0.576
  motion: loop
  waypoints:
  - [23.469, 11.666]
  - [25.613, 11.81]
  - [25.535, 12.982]
  - [23.39, 12.838]
- radius: 0.32
  speed: 0.202
  motion: pingpong
  waypoints:
  - [23.166, 15.313]
  - [26.926, 15.313]
- radius: 0.302
  speed: 0.48
  motion: pingpong
  waypoints:
  - [23.269, 10.499]
  - [27.02, 10.751]
timeout: 130.0
seed: 125
