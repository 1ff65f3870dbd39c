<?xml version="1.0"?>
<!-- Visual geometry as the replay page reads it (tests/world/link_visuals_test.cpp). -->
<robot name="visual_bot">
  <material name="orange"><color rgba="1 0.5 0 1"/></material>
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><box size="0.4 0.3 0.2"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <geometry><cylinder radius="0.05" length="0.3"/></geometry>
    </visual>
    <collision><geometry><box size="0.5 0.5 0.5"/></geometry></collision>
  </link>
  <link name="hand">
    <visual>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="package://vis/meshes/cube.stl" scale="0.2 0.1 0.05"/></geometry>
    </visual>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="twin">
    <visual>
      <geometry><mesh filename="package://vis/meshes/cube.stl" scale="0.2 0.1 0.05"/></geometry>
    </visual>
  </link>
  <link name="flat">
    <visual><geometry><mesh filename="package://vis/meshes/flat.stl"/></geometry></visual>
  </link>
  <link name="broken">
    <visual><geometry><sphere radius="0.1"/></geometry></visual>
    <visual>
      <geometry><mesh filename="package://vis/meshes/none.stl"/></geometry>
    </visual>
  </link>
  <link name="bare">
    <collision><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <joint name="hand_joint" type="fixed"><parent link="base_link"/><child link="hand"/></joint>
  <joint name="twin_joint" type="fixed"><parent link="base_link"/><child link="twin"/></joint>
  <joint name="flat_joint" type="fixed"><parent link="base_link"/><child link="flat"/></joint>
  <joint name="broken_joint" type="fixed"><parent link="base_link"/><child link="broken"/></joint>
  <joint name="bare_joint" type="fixed"><parent link="base_link"/><child link="bare"/></joint>
</robot>
