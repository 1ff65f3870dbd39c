name: lab_l_room
description: >
  Written from docs/scenario-format.md alone: an L-shaped lab (a wall with a 1.1 m gap), the
  dual-arm robot, two parts on a 0.75 m bench near its back edge, a bottle on a low cart
  table, all to a tray region on a 0.45 m side table beyond the gap; a person walks across the
  gap, the first grasp slips once, and the right arm breaks at 40 s (the bench here is 0.7 m).
  It FAILS today under both executives (issue 19; the closing note of 2026-12-22 has the
  runs): after carrying part_a to the side table, MoveTo(left, tray#1) arrives at the pose
  sampled for the release and then "does not reach" it; with the bench at 0.75 m no base pose
  reaches part_a at all, although `pabt validate` accepts the file. Kept out of the tests as
  a reproducer until it works.
seed: 3

robot:
  urdf: ../../scenarios/robots/dual_arm.urdf
  start: {x: -2.5, y: -1.5, theta: 1.57}

floor: {min: [-4, -3], max: [4, 3]}

furniture:
  - {name: wall_a, size: [0.1, 2.2, 1.0], position: [0.0, -1.9, 0.5]}
  - {name: wall_b, size: [0.1, 1.8, 1.0], position: [0.0, 2.1, 0.5]}
  - {name: bench, size: [1.4, 0.6, 0.7], position: [-2.6, 1.6, 0.35]}
  - {name: low_table, size: [0.6, 0.6, 0.4], position: [-1.2, -2.3, 0.2]}
  - {name: side_table, size: [0.8, 0.5, 0.45], position: [2.8, 0.9, 0.225]}

objects:
  - {name: part_a, shape: box, size: [0.05, 0.05, 0.05], position: [-2.9, 1.75, 0.725], color: red}
  - {name: part_b, shape: box, size: [0.05, 0.05, 0.08], position: [-2.3, 1.72, 0.74], color: blue}
  - {name: bottle, shape: cylinder, radius: 0.03, length: 0.12, position: [-1.2, -2.25, 0.46], color: green}

regions:
  - {name: tray, min: [2.45, 0.72, 0.45], max: [3.15, 1.08, 0.75]}

movers:
  - name: person
    shape: cylinder
    radius: 0.25
    length: 1.7
    waypoints: [[0.0, -3.0, 0.85], [0.0, 3.0, 0.85]]
    speed: 0.4
    mode: back_and_forth
    start_time: 5

faults:
  - name: first_grasp_slips
    slip: {after: 2.0, count: 1}
  - name: right_arm_dies
    arm_breaks: {arm: right, at: 40}

goals:
  - in_region(part_a, tray)
  - in_region(part_b, tray)
  - in_region(bottle, tray)

limits: {max_sim_time: 400}

expect:
  outcome: goal_reached
