# expect: 9:15: goals[0]: a goal must be ground: '*' is not allowed in 'in_region(*, goal_zone)'
robot:
  urdf: ../robots/tiny.urdf
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
goals:
  - in_region(*, goal_zone)
