# expect: 13:27: a 'when' fact is one fact: 'holding' and 'in_region' cannot be combined (use two events)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
regions:
  - name: goal_zone
    min: [0, 0, 0]
    max: [1, 1, 1]
events:
  - name: e
    when: {holding: cube, in_region: goal_zone}
    remove_object: cube
