name: gen132_office_standing
map: ../../maps/office.yaml
start: [36.875, 28.425, -0.3859]
goal: [24.925, 27.425]
robot: {radius: 0.25}
obstacles:
- radius: 0.471
  waypoints:
  - [27.469, 27.085]
timeout: 110.0
seed: 132
