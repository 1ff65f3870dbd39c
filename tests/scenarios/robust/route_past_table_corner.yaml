name: route_past_table_corner
description: >
  Derived from `pabt generate scene --family furniture --seed 10` (issue 19). The robot grasps
  the cube at the table's north-west corner and drives to the shelf. The route, checked every
  2.5 cm as it is planned, passes the corner with no clearance; swept as the base drives it
  (2 mm a step) it grazes the table, and the drive stops against it. A route is swept again
  at the controller's spacing and planned with clearance when it grazes
  (DomainParams::route_sweep_resolution, route_clearance).
seed: 2

robot:
  urdf: ../../../scenarios/robots/single_arm.urdf
  start: {x: -2.7, y: -0.017, theta: 0}
  arm_start: {arm: [0.0, -1.2, 2.4, 0.3]}

floor: {min: [-3.5, -2.75], max: [3.5, 2.75]}

furniture:
  - {name: table, size: [0.625, 0.838, 0.616], position: [-0.355, -1.278, 0.308], color: brown}
  - {name: shelf, size: [1.283, 0.316, 0.707], position: [1.5, 2.592, 0.354], color: white}

objects:
  - {name: cube, shape: box, size: [0.05, 0.05, 0.05], position: [-0.451, -0.946, 0.641], color: green}

regions:
  - {name: shelf_top, min: [0.958, 2.514, 0.707], max: [2.041, 2.67, 1.007]}

goals:
  - in_region(cube, shelf_top)

limits: {max_sim_time: 100}

expect:
  outcome: goal_reached
