# expect: 8:18: set_battery: must be <= the battery capacity (100), got 150
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
events:
  - name: e
    at: 2
    set_battery: 150
