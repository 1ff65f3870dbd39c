# expect: 7:11: mass: expected a number, got 'heavy'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    mass: heavy
