name: gen108_office_standing
map: ../../maps/office.yaml
start: [9.525, 12.975, -1.9808]
goal: [38.975, 4.675]
robot: {radius: 0.15}
obstacles:
- radius: 0.422
  waypoints:
  - [19.281, 14.519]
- radius: 0.262
  waypoints:
  - [18.331, 14.665]
  appear: true
  start_time: 7.9
- radius: 0.305
  waypoints:
  - [17.658, 14.454]
timeout: 220.0
seed: 108
