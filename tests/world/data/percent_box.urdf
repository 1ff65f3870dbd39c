<?xml version="1.0"?>
<robot name="test_arm">
  <link name="base_link">
    <collision><geometry><box size="0.4 0.4 0.2"/></geometry><origin xyz="0 0 0.12"/></collision>
  </link>
  <joint name="arm_j1" type="revolute">
    <parent link="base_link"/><child link="arm_l1"/>
    <origin xyz="0 0 0.25"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1" effort="1"/>
  </joint>
  <link name="arm_l1"/>
  <joint name="arm_j2" type="revolute">
    <parent link="arm_l1"/><child link="arm_l2"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="1" effort="1"/>
  </joint>
  <link name="arm_l2"/>
  <joint name="arm_j3" type="revolute">
    <parent link="arm_l2"/><child link="hand"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="1" effort="1"/>
  </joint>
  <link name="hand">
    <collision><geometry><box size="0.05 0.05 0.05"/></geometry></collision>
  </link>
  <joint name="hand_to_gripper" type="fixed">
    <parent link="hand"/><child link="arm_gripper"/>
    <origin xyz="0.05 0 0"/>
  </joint>
  <link name="arm_gripper">
    <collision><geometry><box size="0.04 %n 0.03"/></geometry></collision>
  </link>
  <joint name="arm_tcp_joint" type="fixed">
    <parent link="arm_gripper"/><child link="arm_tcp"/>
    <origin xyz="0.08 0 0"/>
  </joint>
  <link name="arm_tcp"/>
</robot>
