# expect: 11:21: goals[0]: bad literal 'in_region(cube goal_zone)': expected ',' or ')' in the argument list
robot:
  urdf: ../robots/tiny.urdf
objects:
  - name: cube
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
goals:
  - "in_region(cube goal_zone)"
