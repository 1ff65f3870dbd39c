# expect: 13:29: robot_in_region: unknown region 'kitchn' (did you mean 'kitchen'?)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
regions:
  - name: kitchen
    min: [0, 0, 0]
    max: [3, 3, 2]
events:
  - name: e
    when: {robot_in_region: kitchn}
    remove_object: cube
