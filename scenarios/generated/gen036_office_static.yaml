name: gen036_office_static
map: ../../maps/office.yaml
start: [38.675, 1.475, 0.8071]
goal: [19.525, 17.975]
robot: {radius: 0.25}
timeout: 190.0
seed: 36
