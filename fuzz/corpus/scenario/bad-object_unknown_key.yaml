# expect: 7:5: unknown key 'positon' in object (did you mean 'position'?); allowed: name, shape, size, radius, length, position, yaw, mass, friction, color, tags
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    positon: [0, 0, 0.05]
