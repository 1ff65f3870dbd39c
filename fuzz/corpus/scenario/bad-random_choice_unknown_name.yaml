# expect: 10:36: remove_object: unknown object 'cub' (did you mean 'cube'?)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: e
    at: 1
    remove_object: {choice: [cube, cub]}
