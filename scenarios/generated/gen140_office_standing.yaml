name: gen140_office_standing
map: ../../maps/office.yaml
start: [16.825, 17.575, 0.2644]
goal: [6.375, 27.825]
robot: {radius: 0.22}
obstacles:
- radius: 0.223
  waypoints:
  - [8.408, 20.439]
timeout: 150.0
seed: 140
