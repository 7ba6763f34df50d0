name: gen049_office_dynamic
map: ../../maps/office.yaml
start: [16.625, 27.825, -1.6079]
goal: [13.375, 18.675]
robot: {radius: 0.15}
obstacles:
- radius: 0.324
  speed: 0.567
  motion: pingpong
  waypoints:
  - [14.457, 26.442]
  - [16.402, 24.988]
- radius: 0.247
  speed: 0.527
  motion: loop
  waypoints:
  - [12.838, 25.124]
  - [15.43, 23.186]
  - [15.914, 23.832]
  - [13.321, 25.77]
timeout: 110.0
seed: 49
