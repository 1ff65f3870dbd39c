name: tuck_beside_table
description: >
  Derived from `pabt generate scene --family furniture --seed 11` (issue 19). The cube is
  11 cm in from the table's east edge; the arm grasps it from beside that edge. Lifted, the
  cylinder hangs below the gripper, and the travel (tucked) configuration would put it back
  into the table where the base stands: the tuck fails there however often it is tried. The
  base must back off before the arm tucks (planner/manipulation/back_off.hpp).
seed: 1

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.7, y: -0.29, theta: 0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3.5, -2.75], max: [3.5, 2.75]}

furniture:
  - {name: table, size: [1.024, 0.542, 0.613], position: [0.008, -1.182, 0.307], color: brown}
  - {name: shelf, size: [1.2, 0.31, 0.545], position: [1.475, 2.595, 0.273], color: white}

objects:
  - {name: item, shape: cylinder, radius: 0.025, length: 0.117, position: [0.41, -1.28, 0.672], color: yellow}

regions:
  - {name: shelf_top, min: [0.976, 2.521, 0.545], max: [1.975, 2.67, 0.845]}

goals:
  - in_region(item, shelf_top)

limits: {max_sim_time: 150}

expect:
  outcome: goal_reached
