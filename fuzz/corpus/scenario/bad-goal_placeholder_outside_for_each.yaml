# expect: 9:15: goals[0]: '_' stands for the objects of a for_each goal; it is not allowed in 'in_region(_, goal_zone)'
robot:
  urdf: ../robots/tiny.urdf
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
goals:
  - in_region(_, goal_zone)
