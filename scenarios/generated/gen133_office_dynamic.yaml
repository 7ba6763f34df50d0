name: gen133_office_dynamic
map: ../../maps/office.yaml
start: [35.025, 17.975, 2.7187]
goal: [15.125, 11.525]
robot: {radius: 0.18}
obstacles:
- radius: 0.318
  speed: 0.455
  motion: loop
  waypoints:
  - [20.631, 16.412]
  - [20.844, 12.336]
  - [19.361, 12.259]
  - [19.148, 16.334]
- radius: 0.244
  speed: 0.26
  motion: pingpong
  waypoints:
  - [30.976, 15.412]
  - [31.04, 12.524]
- radius: 0.271
  speed: 0.258
  motion: pingpong
  waypoints:
  - [24.27, 15.243]
  - [24.431, 12.172]
timeout: 160.0
seed: 133
