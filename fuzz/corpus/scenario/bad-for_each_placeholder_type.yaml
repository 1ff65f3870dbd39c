# expect: 9:22: goal: '_' stands for an object, but argument 1 of hand_empty is an arm
robot:
  urdf: ../robots/tiny.urdf
objects:
  - name: apple
    tags: [fruit]
goals:
  - for_each: fruit
    goal: hand_empty(_)
