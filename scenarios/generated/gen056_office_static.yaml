name: gen056_office_static
map: ../../maps/office.yaml
start: [6.475, 28.975, -1.7822]
goal: [21.075, 23.125]
robot: {radius: 0.18}
timeout: 190.0
seed: 56
