name: gen126_room_12_standing
map: ../../maps/generated/room_12.yaml
start: [7.575, 8.125, -1.8701]
goal: [1.425, 8.425]
robot: {radius: 0.22}
obstacles:
- radius: 0.31
  waypoints:
  - [5.506, 7.162]
- radius: 0.283
  waypoints:
  - [4.276, 8.041]
timeout: 90.0
seed: 126
