name: gen001_office_dynamic
map: ../../maps/office.yaml
start: [33.825, 14.475, 0.4836]
goal: [1.025, 1.125]
robot: {radius: 0.25}
obstacles:
- radius: 0.222
  speed: 0.296
  motion: pingpong
  waypoints:
  - [24.364, 15.271]
  - [24.422, 12.317]
- radius: 0.349
  speed: 0.563
  motion: pingpong
  waypoints:
  - [20.997, 16.407]
  - [21.084, 12.771]
timeout: 240.0
seed: 1
