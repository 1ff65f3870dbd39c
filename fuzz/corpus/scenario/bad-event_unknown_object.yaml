# expect: 10:31: object: unknown object 'cub' (did you mean 'cube'?)
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
events:
  - name: carry
    at: 3
    teleport_object: {object: cub, position: [1, 0, 0.05]}
