# expect: 3:9: robot URDF '../robots/broken.urdf': no <robot> element in broken.urdf
robot:
  urdf: ../robots/broken.urdf
goals: [battery_ok]
