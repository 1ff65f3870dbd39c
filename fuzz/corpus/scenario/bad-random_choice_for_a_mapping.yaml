# expect: 2:8: robot: expected a mapping, got a random {choice}
robot: {choice: [a, b]}
goals: [battery_ok]
