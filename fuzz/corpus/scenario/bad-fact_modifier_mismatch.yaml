# expect: 9:27: 'distance' does not apply to a 'holding' fact (it may have: arm)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: e
    when: {holding: cube, distance: 1}
    remove_object: cube
