name: gen166_room_16_static
map: ../../maps/generated/room_16.yaml
start: [8.975, 8.325, 0.75]
goal: [5.275, 4.125]
robot: {radius: 0.15}
timeout: 90.0
seed: 166
