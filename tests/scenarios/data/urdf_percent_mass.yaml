# The URDF has a printf format in a mass: urdfdom passed it to printf, which aborted.
robot:
  urdf: ../../world/data/percent_mass.urdf
goals: [battery_ok]
