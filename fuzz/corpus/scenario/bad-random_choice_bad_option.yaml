# expect: 7:26: mass: expected a number, got 'heavy'
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    mass: {choice: [0.1, heavy]}
