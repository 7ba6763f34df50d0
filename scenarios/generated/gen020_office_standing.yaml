name: gen020_office_standing
map: ../../maps/office.yaml
start: [29.575, 26.275, -2.6487]
goal: [14.425, 26.475]
robot: {radius: 0.25}
obstacles:
- radius: 0.414
  waypoints:
  - [20.673, 26.066]
- radius: 0.446
  waypoints:
  - [24.074, 27.053]
- radius: 0.341
  waypoints:
  - [20.709, 27.002]
timeout: 130.0
seed: 20
