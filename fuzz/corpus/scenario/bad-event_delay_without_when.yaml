# expect: 10:5: 'delay' applies to a 'when' trigger only
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: e
    at: 2
    delay: 1
    remove_object: cube
