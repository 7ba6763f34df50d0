name: gen169_office_dynamic
map: ../../maps/office.yaml
start: [15.975, 25.725, 1.7326]
goal: [8.075, 8.125]
robot: {radius: 0.15}
obstacles:
- radius: 0.233
  speed: 0.595
  motion: pingpong
  waypoints:
  - [14.633, 18.584]
  - [17.25, 16.868]
- radius: 0.219
  speed: 0.372
  motion: pingpong
  waypoints:
  - [7.008, 13.176]
  - [10.852, 13.176]
- radius: 0.262
  speed: 0.279
  motion: pingpong
  waypoints:
  - [7.38, 12.407]
  - [11.364, 12.407]
timeout: 160.0
seed: 169
