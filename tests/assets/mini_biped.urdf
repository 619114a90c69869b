<?xml version="1.0"?>
<!-- A small biped for the tests: other names, other sizes, 5-DoF legs, no arms. -->
<robot name="mini_biped">
  <link name="hips">
    <inertial><origin xyz="0 0 0.02" rpy="0 0 0"/><mass value="4"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.024"/></inertial>
    <collision><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.12 0.2 0.1"/></geometry></collision>
  </link>
  <link name="left_upper"><inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0012"/></inertial></link>
  <link name="left_pivot"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <link name="left_lower"><inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0008"/></inertial></link>
  <link name="left_ankle"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.1"/><inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/></inertial></link>
  <link name="left_sole_link">
    <inertial><origin xyz="0.01 0 -0.05" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0012"/></inertial>
    <collision><origin xyz="0.01 0 -0.05" rpy="0 0 0"/><geometry><box size="0.16 0.09 0.02"/></geometry></collision>
  </link>
  <joint name="left_hip_roll" type="revolute"><parent link="hips"/><child link="left_pivot"/><origin xyz="0 0.07 -0.03" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="60" velocity="5"/></joint>
  <joint name="left_hip_pitch" type="revolute"><parent link="left_pivot"/><child link="left_upper"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="0.5" effort="60" velocity="5"/></joint>
  <joint name="left_knee_joint" type="revolute"><parent link="left_upper"/><child link="left_lower"/><origin xyz="0 0 -0.24" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="2" effort="80" velocity="5"/></joint>
  <joint name="left_ankle_p" type="revolute"><parent link="left_lower"/><child link="left_ankle"/><origin xyz="0 0 -0.24" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="50" velocity="5"/></joint>
  <joint name="left_ankle_r" type="revolute"><parent link="left_ankle"/><child link="left_sole_link"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="40" velocity="5"/></joint>
  <link name="right_upper"><inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.0075" ixy="0" ixz="0" iyy="0.0075" iyz="0" izz="0.0012"/></inertial></link>
  <link name="right_pivot"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
  <link name="right_lower"><inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.0008"/></inertial></link>
  <link name="right_ankle"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.1"/><inertia ixx="0.00005" ixy="0" ixz="0" iyy="0.00005" iyz="0" izz="0.00005"/></inertial></link>
  <link name="right_sole_link">
    <inertial><origin xyz="0.01 0 -0.05" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0009" iyz="0" izz="0.0012"/></inertial>
    <collision><origin xyz="0.01 0 -0.05" rpy="0 0 0"/><geometry><box size="0.16 0.09 0.02"/></geometry></collision>
  </link>
  <joint name="right_hip_roll" type="revolute"><parent link="hips"/><child link="right_pivot"/><origin xyz="0 -0.07 -0.03" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="60" velocity="5"/></joint>
  <joint name="right_hip_pitch" type="revolute"><parent link="right_pivot"/><child link="right_upper"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1.5" upper="0.5" effort="60" velocity="5"/></joint>
  <joint name="right_knee_joint" type="revolute"><parent link="right_upper"/><child link="right_lower"/><origin xyz="0 0 -0.24" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="2" effort="80" velocity="5"/></joint>
  <joint name="right_ankle_p" type="revolute"><parent link="right_lower"/><child link="right_ankle"/><origin xyz="0 0 -0.24" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="50" velocity="5"/></joint>
  <joint name="right_ankle_r" type="revolute"><parent link="right_ankle"/><child link="right_sole_link"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.5" upper="0.5" effort="40" velocity="5"/></joint>
</robot>
