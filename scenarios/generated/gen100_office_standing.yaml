name: gen100_office_standing
map: ../../maps/office.yaml
start: [0.475, 27.625, 1.2107]
goal: [26.925, 4.375]
robot: {radius: 0.15}
obstacles:
- radius: 0.292
  waypoints:
  - [8.401, 13.983]
- radius: 0.491
  waypoints:
  - [17.056, 11.836]
  appear: true
  start_time: 19.2
- radius: 0.455
  waypoints:
  - [3.603, 15.007]
timeout: 240.0
seed: 100
