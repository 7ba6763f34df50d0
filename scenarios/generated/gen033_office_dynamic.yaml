name: gen033_office_dynamic
map: ../../maps/office.yaml
start: [7.375, 4.025, -0.9156]
goal: [6.125, 27.375]
robot: {radius: 0.22}
obstacles:
- radius: 0.214
  speed: 0.307
  motion: pingpong
  waypoints:
  - [10.03, 17.585]
  - [5.437, 17.585]
timeout: 170.0
seed: 33
