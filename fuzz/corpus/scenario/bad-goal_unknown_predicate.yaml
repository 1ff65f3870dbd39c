# expect: 11:5: goals[0]: unknown predicate 'in_regoin' (did you mean 'in_region'?); known: in_region, holding, hand_empty, near, robot_at, battery_ok, clear_of
robot:
  urdf: ../robots/tiny.urdf
objects:
  - name: cube
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
goals:
  - in_regoin(cube, goal_zone)
