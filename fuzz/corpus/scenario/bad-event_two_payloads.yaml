# expect: 11:5: event 'e' does one thing: 'remove_object' and 'set_battery' cannot be combined (use two events)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: e
    at: 2
    remove_object: cube
    set_battery: 10
