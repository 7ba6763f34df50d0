name: gen196_office_standing
map: ../../maps/office.yaml
start: [11.675, 10.625, 1.2213]
goal: [26.475, 4.425]
robot: {radius: 0.18}
obstacles:
- radius: 0.496
  waypoints:
  - [17.326, 11.588]
timeout: 180.0
seed: 196
