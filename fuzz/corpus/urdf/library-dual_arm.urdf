<?xml version="1.0"?>
<!-- dual_arm: see docs/world.md for the conventions:
     root link = mobile base (frame on the floor at the base centre, x forward, z up);
     arm <a> = revolute joints from the base to link <a>_gripper; TCP = link <a>_tcp.
     Positive pitch (about +y) turns a link downwards. -->
<robot name="dual_arm">
  <material name="base_grey"><color rgba="0.35 0.37 0.40 1"/></material>
  <material name="arm_orange"><color rgba="0.95 0.55 0.15 1"/></material>
  <material name="gripper_dark"><color rgba="0.15 0.15 0.15 1"/></material>

  <!-- Mobile base: 0.5 m square, 0.30 m tall body 2 cm above the floor. -->
  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.17"/>
      <geometry><box size="0.5 0.5 0.3"/></geometry>
      <material name="base_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.17"/>
      <geometry><box size="0.5 0.5 0.3"/></geometry>
    </collision>
    <inertial>
      <origin xyz="0 0 0.17"/>
      <mass value="40"/>
      <inertia ixx="1.13" ixy="0" ixz="0" iyy="1.13" iyz="0" izz="1.67"/>
    </inertial>
  </link>

  <!-- Arm 'left': shoulder yaw, shoulder pitch, elbow pitch, wrist pitch; 0.40 m upper arm,
       0.35 m forearm, TCP 0.12 m beyond the wrist axis. Shoulder 0.52 m above the floor;
       reach from the shoulder: 0.87 m. -->
  <joint name="left_shoulder_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="left_turret"/>
    <origin xyz="0.12 0.16 0.32"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="1.5" effort="60"/>
  </joint>
  <link name="left_turret">
    <visual>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
    <inertial><mass value="1.5"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>

  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="left_turret"/>
    <child link="left_upper_arm"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="1.7" velocity="1.2" effort="60"/>
  </joint>
  <link name="left_upper_arm">
    <visual>
      <origin xyz="0.2 0 0"/>
      <geometry><box size="0.4 0.06 0.06"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0.2 0 0"/>
      <geometry><box size="0.4 0.06 0.06"/></geometry>
    </collision>
    <inertial><origin xyz="0.2 0 0"/><mass value="1.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.016"/></inertial>
  </link>

  <joint name="left_elbow_pitch" type="revolute">
    <parent link="left_upper_arm"/>
    <child link="left_forearm"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" velocity="1.5" effort="40"/>
  </joint>
  <link name="left_forearm">
    <visual>
      <origin xyz="0.175 0 0"/>
      <geometry><box size="0.35 0.05 0.05"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0.175 0 0"/>
      <geometry><box size="0.35 0.05 0.05"/></geometry>
    </collision>
    <inertial><origin xyz="0.175 0 0"/><mass value="0.8"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/></inertial>
  </link>

  <joint name="left_wrist_pitch" type="revolute">
    <parent link="left_forearm"/>
    <child link="left_gripper"/>
    <origin xyz="0.35 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="2.0" effort="20"/>
  </joint>
  <!-- The gripper's palm; the fingers are not simulated as geometry (grasping holds the
       object by a constraint at the TCP). -->
  <link name="left_gripper">
    <visual>
      <origin xyz="0.03 0 0"/>
      <geometry><box size="0.06 0.1 0.04"/></geometry>
      <material name="gripper_dark"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0"/>
      <geometry><box size="0.06 0.1 0.04"/></geometry>
    </collision>
    <inertial><origin xyz="0.03 0 0"/><mass value="0.4"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0004"/></inertial>
  </link>

  <!-- TCP: the grasp point, 6 cm in front of the palm; x = approach direction. -->
  <joint name="left_tcp_joint" type="fixed">
    <parent link="left_gripper"/>
    <child link="left_tcp"/>
    <origin xyz="0.12 0 0"/>
  </joint>
  <link name="left_tcp"/>

  <!-- Arm 'right': shoulder yaw, shoulder pitch, elbow pitch, wrist pitch; 0.40 m upper arm,
       0.35 m forearm, TCP 0.12 m beyond the wrist axis. Shoulder 0.52 m above the floor;
       reach from the shoulder: 0.87 m. -->
  <joint name="right_shoulder_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="right_turret"/>
    <origin xyz="0.12 -0.16 0.32"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="1.5" effort="60"/>
  </joint>
  <link name="right_turret">
    <visual>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1"/>
      <geometry><cylinder radius="0.06" length="0.2"/></geometry>
    </collision>
    <inertial><mass value="1.5"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>

  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="right_turret"/>
    <child link="right_upper_arm"/>
    <origin xyz="0 0 0.2"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="1.7" velocity="1.2" effort="60"/>
  </joint>
  <link name="right_upper_arm">
    <visual>
      <origin xyz="0.2 0 0"/>
      <geometry><box size="0.4 0.06 0.06"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0.2 0 0"/>
      <geometry><box size="0.4 0.06 0.06"/></geometry>
    </collision>
    <inertial><origin xyz="0.2 0 0"/><mass value="1.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.016"/></inertial>
  </link>

  <joint name="right_elbow_pitch" type="revolute">
    <parent link="right_upper_arm"/>
    <child link="right_forearm"/>
    <origin xyz="0.4 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" velocity="1.5" effort="40"/>
  </joint>
  <link name="right_forearm">
    <visual>
      <origin xyz="0.175 0 0"/>
      <geometry><box size="0.35 0.05 0.05"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <collision>
      <origin xyz="0.175 0 0"/>
      <geometry><box size="0.35 0.05 0.05"/></geometry>
    </collision>
    <inertial><origin xyz="0.175 0 0"/><mass value="0.8"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.008"/></inertial>
  </link>

  <joint name="right_wrist_pitch" type="revolute">
    <parent link="right_forearm"/>
    <child link="right_gripper"/>
    <origin xyz="0.35 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" velocity="2.0" effort="20"/>
  </joint>
  <!-- The gripper's palm; the fingers are not simulated as geometry (grasping holds the
       object by a constraint at the TCP). -->
  <link name="right_gripper">
    <visual>
      <origin xyz="0.03 0 0"/>
      <geometry><box size="0.06 0.1 0.04"/></geometry>
      <material name="gripper_dark"/>
    </visual>
    <collision>
      <origin xyz="0.03 0 0"/>
      <geometry><box size="0.06 0.1 0.04"/></geometry>
    </collision>
    <inertial><origin xyz="0.03 0 0"/><mass value="0.4"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.0004"/></inertial>
  </link>

  <!-- TCP: the grasp point, 6 cm in front of the palm; x = approach direction. -->
  <joint name="right_tcp_joint" type="fixed">
    <parent link="right_gripper"/>
    <child link="right_tcp"/>
    <origin xyz="0.12 0 0"/>
  </joint>
  <link name="right_tcp"/>
</robot>
