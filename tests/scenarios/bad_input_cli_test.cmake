# Bad input on the command line and in files that `pabt validate` must refuse: each check
# runs the program and wants exit 2 with one located line (and never a crash, exit 134 or
# 139, or a silent success). Fast: nothing runs longer than a second of simulated time.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
set(DATA "${SOURCE}/tests/scenarios/data")

include("${CMAKE_CURRENT_LIST_DIR}/expect_run.cmake")

# ---- numbers on the command line: the flag named, never NaN, never wrapped or saturated ----
set(quick scenarios/unachievable.yaml)
expect_run(2 ARGS run ${quick} --max-sim-time nan
           ERR_MATCH "--max-sim-time: expected a number in \\(0, 1000000\\], got 'nan'")
expect_run(2 ARGS run ${quick} --max-sim-time inf ERR_MATCH "--max-sim-time: expected")
expect_run(2 ARGS run ${quick} --trace-poses-hz nan
           ERR_MATCH "--trace-poses-hz: expected a number in \\[0, 1000\\], got 'nan'")
expect_run(2 ARGS run ${quick} --trace-poses-hz inf ERR_MATCH "--trace-poses-hz: expected")
expect_run(2 ARGS run ${quick} --max-sim-time 1e400 ERR_MATCH "--max-sim-time: expected")
expect_run(2 ARGS run ${quick} --seed -1
           ERR_MATCH "--seed: expected an integer in \\[0, 18446744073709551615\\], got '-1'")
expect_run(2 ARGS run ${quick} --seed 99999999999999999999 ERR_MATCH "--seed: expected")
expect_run(2 ARGS run ${quick} --search-weight nan ERR_MATCH "--search-weight: expected")
expect_run(2 ARGS batch ${quick} --seeds 1 --out ${WORK}/r.jsonl --timeout nan
           ERR_MATCH "--timeout: expected a number in")
expect_run(2 ARGS batch ${quick} --seeds 1 --out ${WORK}/r.jsonl --jobs -1
           ERR_MATCH "--jobs: expected an integer in \\[1, 1024\\], got '-1'")
expect_run(2 ARGS batch ${quick} --seeds 1..1000000000 --out ${WORK}/r.jsonl
           ERR_MATCH "--seeds 1..1000000000: .* is more than 1000000 runs")

# ---- commands ----
expect_run(2 ARGS frobnicate ERR_MATCH "unknown command 'frobnicate'; the commands are run, ")
expect_run(2 ARGS rnu x.yaml ERR_MATCH "unknown command 'rnu' \\(did you mean 'run'\\?\\)")
expect_run(0 ARGS --version OUT_MATCH "^pabt [0-9]+\\.[0-9]+\\.[0-9]+")
# The documented export: the --format value outlived its option's callback only by luck
# (CLI11 wrote it into a freed string; AddressSanitizer: heap-use-after-free).
expect_run(0 ARGS export ${quick} --format btcpp-xml --initial OUT_MATCH "<root BTCPP_format=\"4\"")

# ---- files and folders ----
file(MAKE_DIRECTORY "${WORK}/empty")
expect_run(2 ARGS validate ${WORK}/empty ERR_MATCH "no scenario files")
expect_run(2 ARGS test ${WORK}/empty ERR_MATCH "no scenario files")
string(REPEAT "n" 300 long_name)
expect_run(2 ARGS validate ${WORK}/${long_name}.yaml ERR_MATCH "File name too long")
file(CREATE_LINK loop.yaml "${WORK}/loop.yaml" SYMBOLIC)
expect_run(2 ARGS validate ${WORK}/loop.yaml ERR_MATCH "loop.yaml: cannot read \\(Too many levels")

# A folder the user may not read. Root reads every folder, so as root the program runs as
# `nobody` (setpriv, util-linux), from a copy in /tmp: the build tree's parents may be closed
# to other users.
string(MD5 perm_tag "${WORK}")
set(perm "/tmp/pabt-perm-${perm_tag}")
file(REMOVE_RECURSE "${perm}")
file(MAKE_DIRECTORY "${perm}/locked")
file(COPY "${SOURCE}/${quick}" DESTINATION "${perm}/locked")
file(COPY "${PABT}" DESTINATION "${perm}")
get_filename_component(pabt_name "${PABT}" NAME)
file(CHMOD "${perm}/locked" PERMISSIONS OWNER_READ)  # no x: nothing inside can be opened
execute_process(COMMAND id -u OUTPUT_VARIABLE uid OUTPUT_STRIP_TRAILING_WHITESPACE)
set(as_user "")
if(uid STREQUAL "0")
  find_program(SETPRIV setpriv REQUIRED)
  set(as_user "${SETPRIV}" --reuid=65534 --regid=65534 --clear-groups)
endif()
foreach(target locked locked/unachievable.yaml)
  execute_process(COMMAND ${as_user} "${perm}/${pabt_name}" validate "${perm}/${target}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${perm}/${target}: cannot read \\(Permission denied\\)")
    file(CHMOD "${perm}/locked" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
    message(FATAL_ERROR "validate ${target} in a folder without permission: exit ${rc}\n${err}")
  endif()
endforeach()
file(CHMOD "${perm}/locked" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
file(REMOVE_RECURSE "${perm}")

# ---- write errors name the file ----
expect_run(2 ARGS run ${quick} --quiet --trace /dev/full ERR_MATCH "/dev/full: cannot write the trace")
expect_run(2 ARGS run ${quick} --quiet --report /dev/full ERR_MATCH "/dev/full: cannot write the report")
expect_run(2 ARGS run ${quick} --quiet --dot-dir /dev/full/dot ERR_MATCH "/dev/full/dot")
expect_run(2 ARGS batch ${quick} --seeds 1 --quiet -o /dev/full
           ERR_MATCH "/dev/full: cannot write the results")

# ---- summarize counts only outcomes that exist ----
file(WRITE "${WORK}/bogus.jsonl"
     "{\"job\": 0, \"scenario\": \"s\", \"seed\": 1, \"executive\": \"pabt\", \"outcome\": \"bogus\", \"expected_outcome\": \"bogus\", \"success\": true}\n")
expect_run(2 ARGS summarize ${WORK}/bogus.jsonl
           ERR_MATCH "bogus.jsonl:1: not a batch result: unknown outcome 'bogus'")

# ---- validate refuses what run would refuse, at the place in the file ----
expect_run(2 ARGS validate ${DATA}/arm_start_wrong_count.yaml
           ERR_MATCH "arm_start_wrong_count.yaml:5:20: scene: robot.arm_start: arm 'arm' has 4 joints, 6 values given")
# (run too: the world's own load checks the names when no check ran before it)
foreach(command validate run)
  expect_run(2 ARGS ${command} ${DATA}/self_collision_unknown_link.yaml
             ERR_MATCH "self_collision_unknown_link.yaml:5:53: scene: robot.self_collision: disable: unknown link 'wrist' \\(robot 'single_arm'\\)")
endforeach()
expect_run(2 ARGS validate ${DATA}/self_collision_not_a_pair.yaml
           ERR_MATCH "self_collision_not_a_pair.yaml:5:14: enable\\[0\\]: expected a pair of link names \\[A, B\\], got 3 items")
expect_run(2 ARGS validate ${DATA}/robot_start_in_furniture.yaml
           ERR_MATCH "robot_start_in_furniture.yaml:4:10: the robot at its start .* touches furniture 'table'")
expect_run(2 ARGS validate ${DATA}/object_inside_furniture.yaml
           ERR_MATCH "object_inside_furniture.yaml:10:12: object 'cube' is inside furniture 'table'")
expect_run(2 ARGS validate ${DATA}/object_floating.yaml
           ERR_MATCH "object_floating.yaml:8:12: object 'cube' floats: its bottom is at z = 1.48 m")
expect_run(2 ARGS validate ${DATA}/object_below_floor.yaml
           ERR_MATCH "object_below_floor.yaml:8:12: object 'cube' reaches below the floor")
expect_run(2 ARGS validate ${DATA}/region_out_of_reach.yaml
           ERR_MATCH "region_out_of_reach.yaml:12:12: region 'shelf_top' starts at z = 1.9 m, out of every arm's reach")
expect_run(2 ARGS validate ${DATA}/object_out_of_reach.yaml
           ERR_MATCH "object_out_of_reach.yaml:13:12: object 'wrench' is out of reach: no collision-free base pose")
expect_run(2 ARGS validate ${DATA}/region_behind_bench.yaml
           ERR_MATCH "region_behind_bench.yaml:14:12: region 'bench_back' is out of reach: no collision-free base pose")
# The reach check is validate's only (it costs a tenth of a run): run loads the file and its
# first MoveTo names the same problem.
expect_run(1 ARGS run ${DATA}/object_out_of_reach.yaml
           OUT_MATCH "unachievable: reachable\\(arm, wrench\\) \\(MoveTo: no free base pose")
expect_run(2 ARGS validate ${DATA}/fault_unknown_template.yaml
           ERR_MATCH "fault_unknown_template.yaml:11:[0-9]+: action: unknown action 'Grasp'.*the actions are MoveTo, Pick")
expect_run(2 ARGS validate ${DATA}/urdf_nan_size.yaml
           ERR_MATCH "urdf_nan_size.yaml:3:9: robot URDF 'nan_box.urdf': [^ ]*nan_box.urdf:30: does not parse as URDF: Unable to parse component \\[nan\\]")
# A printf format in a URDF number: urdfdom handed it to printf as the format, which aborted
# the program (exit 134, found by scripts/mutation-check.py).
expect_run(2 ARGS validate ${DATA}/urdf_percent_mass.yaml
           ERR_MATCH "urdf_percent_mass.yaml:3:9: robot URDF '[^']*percent_mass.urdf': [^ ]*percent_mass.urdf:12: <mass> value=\"%s%s%n\": a '%' is refused")
# Joints and arm groups the URDF contradicts: the scenario's entry, the URDF's file and line.
expect_run(2 ARGS validate ${DATA}/held_joint_out_of_limits.yaml
           ERR_MATCH "held_joint_out_of_limits.yaml:4:28: robot.joints.head_pan_joint: [^ ]*torso_head_arm.urdf:42: joint 'head_pan_joint': position 2 is outside its limits \\[-1.5, 1.5\\]")
expect_run(2 ARGS validate ${DATA}/held_joint_unknown.yaml
           ERR_MATCH "held_joint_unknown.yaml:6:17: robot.joints.neck_joint: [^ ]*torso_head_arm.urdf: the robot has no joint 'neck_joint'")
expect_run(2 ARGS validate ${DATA}/arm_group_not_a_chain.yaml
           ERR_MATCH "arm_group_not_a_chain.yaml:7:17: robot.arms\\[0\\].tip_link: [^ ]*torso_head_arm.urdf:90: arm group 'arm': tip_link 'hand_link' is not below base_link 'head_link'")
expect_run(2 ARGS validate ${DATA}/arm_group_missing_link.yaml
           ERR_MATCH "arm_group_missing_link.yaml:7:17: robot.arms\\[0\\].tip_link: [^ ]*torso_head_arm.urdf: arm group 'arm': tip_link 'palm_link' is not a link of the robot")
expect_run(2 ARGS validate ${DATA}/arm_group_missing_gripper_joint.yaml
           ERR_MATCH "arm_group_missing_gripper_joint.yaml:8:25: robot.arms\\[0\\].gripper.joints: [^ ]*torso_head_arm.urdf: arm group 'arm': gripper joint 'thumb_joint' is not a joint of the robot")
expect_run(2 ARGS validate ${DATA}/arm_groups_share_a_joint.yaml
           ERR_MATCH "arm_groups_share_a_joint.yaml:10:[0-9]+: robot.arms\\[1\\]: [^ ]*torso_head_arm.urdf:[0-9]+: arm groups 'arm' and 'other' share joint 'shoulder_yaw_joint'")
expect_run(2 ARGS validate ${DATA}/mimic_no_leader.yaml
           ERR_MATCH "mimic_no_leader.yaml:3:9: robot URDF 'mimic_no_leader.urdf': [^ ]*mimic_no_leader.urdf:31: joint 'finger_joint' mimics joint 'thumb_joint', which the robot does not have")
# ... and the library stays valid.
expect_run(0 ARGS validate scenarios)
