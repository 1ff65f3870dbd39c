# expect: 7:8: low: must be <= the capacity (50), got 60
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
battery:
  capacity: 50
  low: 60
