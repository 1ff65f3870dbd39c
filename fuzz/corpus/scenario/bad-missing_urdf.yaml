# expect: 3:3: missing required key 'urdf' in robot
robot:
  start: {x: 0, y: 0}
goals: [battery_ok]
