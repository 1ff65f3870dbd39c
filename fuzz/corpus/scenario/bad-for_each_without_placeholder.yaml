# expect: 13:11: goal: a for_each goal uses '_' for each tagged object; 'in_region(apple, goal_zone)' has none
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
  - for_each: fruit
    goal: in_region(apple, goal_zone)
