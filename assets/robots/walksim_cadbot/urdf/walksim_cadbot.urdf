<?xml version="1.0"?>
<!-- written by scripts/make-cadbot.py -->
<robot name="walksim_cadbot">
  <link name="pelvis">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="4.48"/><inertia ixx="0.019942" ixy="0.00453471" ixz="0.00170908" iyy="0.0129972" iyz="-0.00416171" izz="0.0218705"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p119x0p221x0p102.stl"/></geometry><material name="body"><color rgba="0.85 0.85 0.88 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p119x0p221x0p102.stl"/></geometry></collision>
  </link>
  <link name="torso">
    <inertial><origin xyz="0 0 0.17" rpy="0 0 0"/><mass value="8.96"/><inertia ixx="0.134201" ixy="0.0042527" ixz="0.00273207" iyy="0.10408" iyz="-0.00301963" izz="0.0664095"/></inertial>
    <visual><origin xyz="0 0 0.17" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p153x0p255x0p34.stl"/></geometry><material name="body"><color rgba="0.85 0.85 0.88 1"/></material></visual>
    <collision><origin xyz="0 0 0.17" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p153x0p255x0p34.stl"/></geometry></collision>
  </link>
  <joint name="waist" type="fixed">
    <parent link="pelvis"/><child link="torso"/><origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="0 0 0.102" rpy="0 0 0"/><mass value="2.24"/><inertia ixx="0.00788546" ixy="-5.42592e-05" ixz="-0.000551676" iyy="0.0086233" iyz="-0.000705399" izz="0.00647251"/></inertial>
    <visual><origin xyz="0 0 0.102" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p136x0p119x0p17.stl"/></geometry><material name="head"><color rgba="0.9 0.75 0.3 1"/></material></visual>
    <collision><origin xyz="0 0 0.102" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p136x0p119x0p17.stl"/></geometry></collision>
  </link>
  <joint name="neck" type="fixed">
    <parent link="torso"/><child link="head"/><origin xyz="0 0 0.357" rpy="0 0 0"/>
  </joint>
  <link name="camera">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.028"/><inertia ixx="3.03307e-06" ixy="-8.95897e-08" ixz="-1.10798e-07" iyy="2.77418e-06" iyz="-6.03224e-08" izz="3.29625e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0255x0p0255x0p0255.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="head"/><child link="camera"/><origin xyz="0.07225 0 0.102" rpy="0 0 0"/>
  </joint>
  <link name="l_hip_pitch_link">
    <inertial><origin xyz="0 0 -0.0255" rpy="0 0 0"/><mass value="0.336"/><inertia ixx="0.000172039" ixy="-4.51652e-07" ixz="1.41489e-06" iyy="0.000174379" iyz="-7.59431e-06" izz="0.000195746"/></inertial>
    <visual><origin xyz="0 0 -0.0255" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p051.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="pelvis"/><child link="l_hip_pitch_link"/><origin xyz="0 0.085 -0.051" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.7" effort="95.2" velocity="5"/>
  </joint>
  <link name="l_hip_roll_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.336"/><inertia ixx="0.000198301" ixy="1.74265e-06" ixz="1.29026e-06" iyy="0.000180885" iyz="9.3532e-06" izz="0.000215576"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p0595.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_pitch_link"/><child link="l_hip_roll_link"/><origin xyz="0 0 -0.051" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.6" effort="71.4" velocity="4"/>
  </joint>
  <link name="l_thigh">
    <inertial><origin xyz="0 0 -0.1445" rpy="0 0 0"/><mass value="2.8"/><inertia ixx="0.0193726" ixy="0.000549011" ixz="0.00532429" iyy="0.0212636" iyz="-0.0019237" izz="0.00579169"/></inertial>
    <visual><origin xyz="0 0 -0.1445" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0935x0p085x0p289.stl"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.1445" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0935x0p085x0p289.stl"/></geometry></collision>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="l_hip_roll_link"/><child link="l_thigh"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.52" upper="0.785" effort="38.08" velocity="4"/>
  </joint>
  <link name="l_shank">
    <inertial><origin xyz="0 0 -0.1445" rpy="0 0 0"/><mass value="1.96"/><inertia ixx="0.0130794" ixy="0.000797799" ixz="-0.00403962" iyy="0.0141784" iyz="0.00212274" izz="0.0038492"/></inertial>
    <visual><origin xyz="0 0 -0.1445" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0765x0p0765x0p289.stl"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.1445" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0765x0p0765x0p289.stl"/></geometry></collision>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/><child link="l_shank"/><origin xyz="0 0 -0.289" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="119" velocity="6"/>
  </joint>
  <link name="l_ankle_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.168"/><inertia ixx="7.27199e-05" ixy="1.05012e-06" ixz="-3.19312e-07" iyy="6.59802e-05" iyz="-2.04713e-06" izz="7.97838e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p051x0p051x0p051.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/><child link="l_ankle_link"/><origin xyz="0 0 -0.289" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.8" effort="71.4" velocity="5"/>
  </joint>
  <link name="l_foot">
    <inertial><origin xyz="0 0 -0.0765" rpy="0 0 0"/><mass value="0.784"/><inertia ixx="0.00106889" ixy="0.000255696" ixz="-0.000270624" iyy="0.00237649" iyz="0.000337995" izz="0.00305923"/></inertial>
    <visual><origin xyz="0 0 -0.0765" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p187x0p119x0p0255.stl"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.0765" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p187x0p119x0p0255.stl"/></geometry></collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_link"/><child link="l_foot"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="47.6" velocity="5"/>
  </joint>
  <link name="l_shoulder_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.224"/><inertia ixx="0.000131429" ixy="-4.81684e-06" ixz="3.88918e-06" iyy="0.000120881" iyz="-2.08001e-07" izz="0.000144197"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p0595.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="l_shoulder_link"/><origin xyz="0 0.1615 0.306" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="19.04" velocity="4"/>
  </joint>
  <link name="l_upper_arm">
    <inertial><origin xyz="0 0 -0.10625" rpy="0 0 0"/><mass value="1.12"/><inertia ixx="0.00418682" ixy="-0.000318455" ixz="0.00107776" iyy="0.00426189" iyz="0.000958191" izz="0.00130217"/></inertial>
    <visual><origin xyz="0 0 -0.10625" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p2125.stl"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.10625" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p2125.stl"/></geometry></collision>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_link"/><child link="l_upper_arm"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1.8" effort="19.04" velocity="4"/>
  </joint>
  <link name="l_forearm">
    <inertial><origin xyz="0 0 -0.102" rpy="0 0 0"/><mass value="0.84"/><inertia ixx="0.00309462" ixy="-1.52642e-06" ixz="-3.9271e-05" iyy="0.00309107" iyz="-0.00010597" izz="0.000368825"/></inertial>
    <visual><origin xyz="0 0 -0.102" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p051x0p051x0p204.stl"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.102" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p051x0p051x0p204.stl"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/><origin xyz="0 0 -0.2125" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="0" effort="14.28" velocity="4"/>
  </joint>
  <link name="r_hip_pitch_link">
    <inertial><origin xyz="0 0 -0.0255" rpy="0 0 0"/><mass value="0.336"/><inertia ixx="0.000172102" ixy="7.4876e-07" ixz="1.81071e-06" iyy="0.000175774" iyz="9.23519e-06" izz="0.000194288"/></inertial>
    <visual><origin xyz="0 0 -0.0255" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p051.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="pelvis"/><child link="r_hip_pitch_link"/><origin xyz="0 -0.085 -0.051" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.7" effort="95.2" velocity="5"/>
  </joint>
  <link name="r_hip_roll_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.336"/><inertia ixx="0.000196151" ixy="8.16487e-06" ixz="-3.31828e-06" iyy="0.000182826" iyz="-6.36308e-06" izz="0.000215785"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p0595.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_pitch_link"/><child link="r_hip_roll_link"/><origin xyz="0 0 -0.051" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.35" effort="71.4" velocity="4"/>
  </joint>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.1445" rpy="0 0 0"/><mass value="2.8"/><inertia ixx="0.0203895" ixy="0.00101417" ixz="-0.003474" iyy="0.0201344" iyz="0.00466395" izz="0.00590399"/></inertial>
    <visual><origin xyz="0 0 -0.1445" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0935x0p085x0p289.stl"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.1445" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0935x0p085x0p289.stl"/></geometry></collision>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="r_hip_roll_link"/><child link="r_thigh"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785" upper="0.52" effort="38.08" velocity="4"/>
  </joint>
  <link name="r_shank">
    <inertial><origin xyz="0 0 -0.1445" rpy="0 0 0"/><mass value="1.96"/><inertia ixx="0.0144868" ixy="-0.000222331" ixz="-0.00115944" iyy="0.0141516" iyz="-0.00232582" izz="0.00246857"/></inertial>
    <visual><origin xyz="0 0 -0.1445" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0765x0p0765x0p289.stl"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.1445" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0765x0p0765x0p289.stl"/></geometry></collision>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shank"/><origin xyz="0 0 -0.289" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="119" velocity="6"/>
  </joint>
  <link name="r_ankle_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.168"/><inertia ixx="7.15714e-05" ixy="-3.04292e-06" ixz="-9.05e-08" iyy="6.81303e-05" iyz="3.77107e-06" izz="7.87823e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p051x0p051x0p051.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/><child link="r_ankle_link"/><origin xyz="0 0 -0.289" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.8" effort="71.4" velocity="5"/>
  </joint>
  <link name="r_foot">
    <inertial><origin xyz="0 0 -0.0765" rpy="0 0 0"/><mass value="0.784"/><inertia ixx="0.00120043" ixy="0.000267901" ixz="0.000513068" iyy="0.00233341" iyz="-0.000369792" izz="0.00297078"/></inertial>
    <visual><origin xyz="0 0 -0.0765" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p187x0p119x0p0255.stl"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.0765" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p187x0p119x0p0255.stl"/></geometry></collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_link"/><child link="r_foot"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="47.6" velocity="5"/>
  </joint>
  <link name="r_shoulder_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.224"/><inertia ixx="0.000132256" ixy="1.36325e-06" ixz="-1.29253e-06" iyy="0.000119967" iyz="-4.82981e-06" izz="0.000144284"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p0595.stl"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="r_shoulder_link"/><origin xyz="0 -0.1615 0.306" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="19.04" velocity="4"/>
  </joint>
  <link name="r_upper_arm">
    <inertial><origin xyz="0 0 -0.10625" rpy="0 0 0"/><mass value="1.12"/><inertia ixx="0.00437491" ixy="0.000209051" ixz="0.000766856" iyy="0.00428809" iyz="-0.000942443" izz="0.00108787"/></inertial>
    <visual><origin xyz="0 0 -0.10625" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p2125.stl"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.10625" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p0595x0p0595x0p2125.stl"/></geometry></collision>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_link"/><child link="r_upper_arm"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.8" upper="0.2" effort="19.04" velocity="4"/>
  </joint>
  <link name="r_forearm">
    <inertial><origin xyz="0 0 -0.102" rpy="0 0 0"/><mass value="0.84"/><inertia ixx="0.00296088" ixy="-0.000119244" ixz="-0.000578393" iyy="0.00298932" iyz="-0.000513529" izz="0.000604317"/></inertial>
    <visual><origin xyz="0 0 -0.102" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p051x0p051x0p204.stl"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.102" rpy="0 0 0"/><geometry><mesh filename="../meshes/box_0p051x0p051x0p204.stl"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/><origin xyz="0 0 -0.2125" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="0" effort="14.28" velocity="4"/>
  </joint>
</robot>
