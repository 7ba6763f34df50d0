name: gen166_room_16_standing
map: ../../maps/generated/room_16.yaml
start: [8.975, 8.325, 0.75]
goal: [5.275, 4.125]
robot: {radius: 0.15}
obstacles:
- radius: 0.384
  waypoints:
  - [7.438, 7.53]
  appear: true
  start_time: 0.7
- radius: 0.258
  waypoints:
  - [6.199, 6.86]
  appear: true
  start_time: 1.2
timeout: 90.0
seed: 166
