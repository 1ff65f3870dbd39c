<?xml version="1.0"?>
<!-- The joint 'wrist' names a child link 'hand' that the file never defines. -->
<robot name="missing_link">
  <link name="base_link"/>
  <link name="arm_turret"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="arm_turret"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="arm_turret"/>
    <child link="hand"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
</robot>
