name: gen198_room_19_static
map: ../../maps/generated/room_19.yaml
start: [1.325, 5.975, -2.9355]
goal: [6.575, 4.175]
robot: {radius: 0.25}
timeout: 90.0
seed: 198
