name: gen054_room_05_standing
map: ../../maps/generated/room_05.yaml
start: [4.825, 5.425, 1.7995]
goal: [6.575, 0.475]
robot: {radius: 0.22}
obstacles:
- radius: 0.487
  waypoints:
  - [5.559, 1.662]
- radius: 0.319
  waypoints:
  - [5.026, 2.662]
timeout: 90.0
seed: 54
