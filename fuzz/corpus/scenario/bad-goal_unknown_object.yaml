# expect: 11:16: goals[0]: unknown object 'cub' (did you mean 'cube'?)
robot:
  urdf: ../robots/tiny.urdf
objects:
  - name: cube
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
goals:
  - "in_region(cub, goal_zone)"
