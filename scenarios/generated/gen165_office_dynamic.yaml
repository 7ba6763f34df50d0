name: gen165_office_dynamic
map: ../../maps/office.yaml
start: [19.775, 22.375, 0.19]
goal: [35.275, 10.475]
robot: {radius: 0.15}
obstacles:
- radius: 0.226
  speed: 0.571
  motion: pingpong
  waypoints:
  - [24.44, 12.074]
  - [24.466, 15.366]
timeout: 170.0
seed: 165
