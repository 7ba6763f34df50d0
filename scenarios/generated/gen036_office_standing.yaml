name: gen036_office_standing
map: ../../maps/office.yaml
start: [38.675, 1.475, 0.8071]
goal: [19.525, 17.975]
robot: {radius: 0.25}
obstacles:
- radius: 0.242
  waypoints:
  - [37.087, 12.351]
  appear: true
  start_time: 7.6
- radius: 0.239
  waypoints:
  - [34.049, 15.34]
timeout: 190.0
seed: 36
