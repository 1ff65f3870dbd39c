# expect: 12:15: for_each: unknown tag 'fruti' (did you mean 'fruit'?): no object has it
robot:
  urdf: ../robots/tiny.urdf
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
objects:
  - name: apple
    tags: [fruit]
goals:
  - for_each: fruti
    goal: in_region(_, goal_zone)
