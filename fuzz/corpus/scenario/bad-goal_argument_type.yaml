# expect: 11:15: goals[0]: 'goal_zone' is the region defined at line 7, not an object
robot:
  urdf: ../robots/tiny.urdf
objects:
  - name: cube
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
goals:
  - in_region(goal_zone, cube)
