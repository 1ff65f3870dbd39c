# expect: 2:1: missing required key 'robot' at the top level
goals: [battery_ok]
