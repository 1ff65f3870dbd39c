# The URDF's gripper box has a NaN size.
robot:
  urdf: nan_box.urdf
goals: [battery_ok]
