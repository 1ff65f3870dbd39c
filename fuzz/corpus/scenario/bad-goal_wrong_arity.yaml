# expect: 11:5: goals[0]: in_region takes 2 arguments (object, region), got 1
robot:
  urdf: ../robots/tiny.urdf
objects:
  - name: cube
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
goals:
  - in_region(cube)
