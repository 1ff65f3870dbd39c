# expect: 7:12: initial: must be <= the capacity (50), got 80
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
battery:
  capacity: 50
  initial: 80
