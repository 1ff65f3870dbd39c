# expect: 6:11: name: 'red cube' is not a valid name: use letters, digits, '_', '-' and '.'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: red cube
