# expect: 7:12: color: unknown colour 'gray' (did you mean 'grey'?); use one of red, green, blue, yellow, orange, grey, white, black, brown, or [r, g, b] / [r, g, b, a] in 0..1
robot:
  urdf: ../robots/tiny.urdf
goals: [battery_ok]
objects:
  - name: cube
    color: gray
