# expect: 7:13: goals[0]: unknown arm 'middle'; the robot's arms: left, right
robot:
  urdf: ../robots/tiny.urdf
objects:
  - name: cube
goals:
  - holding(middle, cube)
