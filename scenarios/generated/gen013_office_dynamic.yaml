name: gen013_office_dynamic
map: ../../maps/office.yaml
start: [30.525, 4.325, -1.8197]
goal: [2.675, 14.075]
robot: {radius: 0.18}
obstacles:
- radius: 0.259
  speed: 0.257
  motion: pingpong
  waypoints:
  - [24.644, 15.76]
  - [24.677, 13.163]
- radius: 0.226
  speed: 0.222
  motion: loop
  waypoints:
  - [32.818, 13.099]
  - [30.042, 11.926]
  - [30.591, 10.627]
  - [33.367, 11.8]
timeout: 220.0
seed: 13
