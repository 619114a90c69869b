<?xml version="1.0"?>
<!-- walksim_humanoid as a CAD exporter writes a robot: the same links, joints, masses and CoMs,
     each link's inertia turned by an rpy of its own (up to 0.4 rad) and written in the link
     frame, so that every link has products of inertia (up to 28% of its largest moment). -->
<robot name="cad_humanoid">
  <link name="pelvis">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="8"/><inertia ixx="0.0492883882" ixy="0.0112079074" ixz="0.00422414524" iyy="0.0321235947" iyz="-0.0102860045" izz="0.0540547171"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.14 0.26 0.12"/></geometry><material name="body"><color rgba="0.85 0.85 0.88 1"/></material></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.14 0.26 0.12"/></geometry></collision>
  </link>
  <link name="torso">
    <inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="16"/><inertia ixx="0.331686799" ixy="0.0105106501" ixz="0.00675248679" iyy="0.2572429" iyz="-0.00746330512" izz="0.164136301"/></inertial>
    <visual><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><box size="0.18 0.3 0.4"/></geometry><material name="body"><color rgba="0.85 0.85 0.88 1"/></material></visual>
    <collision><origin xyz="0 0 0.2" rpy="0 0 0"/><geometry><box size="0.18 0.3 0.4"/></geometry></collision>
  </link>
  <joint name="waist" type="fixed">
    <parent link="pelvis"/><child link="torso"/><origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="0 0 0.12" rpy="0 0 0"/><mass value="4"/><inertia ixx="0.0194895533" ixy="-0.000134105865" ixz="-0.00136350907" iyy="0.0213131991" iyz="-0.00174344908" izz="0.0159973475"/></inertial>
    <visual><origin xyz="0 0 0.12" rpy="0 0 0"/><geometry><box size="0.16 0.14 0.2"/></geometry><material name="head"><color rgba="0.9 0.75 0.3 1"/></material></visual>
    <collision><origin xyz="0 0 0.12" rpy="0 0 0"/><geometry><box size="0.16 0.14 0.2"/></geometry></collision>
  </link>
  <joint name="neck" type="fixed">
    <parent link="torso"/><child link="head"/><origin xyz="0 0 0.42" rpy="0 0 0"/>
  </joint>
  <link name="camera">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="7.5e-06" ixy="5.02925812e-22" ixz="4.23516474e-22" iyy="7.5e-06" iyz="1.05879118e-22" izz="7.5e-06"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.03 0.03 0.03"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="head"/><child link="camera"/><origin xyz="0.085 0 0.12" rpy="0 0 0"/>
  </joint>
  <link name="l_hip_yaw_link">
    <inertial><origin xyz="0 0 -0.03" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.000425207975" ixy="-1.11629309e-06" ixz="3.49700125e-06" iyy="0.000430991632" iyz="-1.87699311e-05" izz="0.000483800393"/></inertial>
    <visual><origin xyz="0 0 -0.03" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.06"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="pelvis"/><child link="l_hip_yaw_link"/><origin xyz="0 0.1 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.52" upper="0.785" effort="80" velocity="4"/>
  </joint>
  <link name="l_hip_roll_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.00049" ixy="-3.38813179e-21" ixz="0" iyy="0.00049" iyz="-1.35525272e-20" izz="0.00049"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.07"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_yaw_link"/><child link="l_hip_roll_link"/><origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="0.6" effort="150" velocity="4"/>
  </joint>
  <link name="l_thigh">
    <inertial><origin xyz="0 0 -0.17" rpy="0 0 0"/><mass value="5"/><inertia ixx="0.0478806768" ixy="0.00135690247" ixz="0.0131593683" iyy="0.0525546525" iyz="-0.00475457651" izz="0.0143146007"/></inertial>
    <visual><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><box size="0.11 0.1 0.34"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><box size="0.11 0.1 0.34"/></geometry></collision>
  </link>
  <joint name="l_hip_pitch" type="revolute">
    <parent link="l_hip_roll_link"/><child link="l_thigh"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.7" effort="200" velocity="5"/>
  </joint>
  <link name="l_shank">
    <inertial><origin xyz="0 0 -0.17" rpy="0 0 0"/><mass value="3.5"/><inertia ixx="0.0323267651" ixy="0.00197182813" ixz="-0.00998427361" iyy="0.0350430445" iyz="0.00524653253" izz="0.0095135904"/></inertial>
    <visual><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><box size="0.09 0.09 0.34"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><box size="0.09 0.09 0.34"/></geometry></collision>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh"/><child link="l_shank"/><origin xyz="0 0 -0.34" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="250" velocity="6"/>
  </joint>
  <link name="l_ankle_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.00018" ixy="-4.44692297e-21" ixz="-1.69406589e-21" iyy="0.00018" iyz="0" izz="0.00018"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.06 0.06 0.06"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank"/><child link="l_ankle_link"/><origin xyz="0 0 -0.34" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.8" effort="150" velocity="5"/>
  </joint>
  <link name="l_foot">
    <inertial><origin xyz="0 0 -0.09" rpy="0 0 0"/><mass value="1.4"/><inertia ixx="0.00264184883" ixy="0.000631973916" ixz="-0.000668868875" iyy="0.00587369913" iyz="0.000835371673" izz="0.00756112204"/></inertial>
    <visual><origin xyz="0 0 -0.09" rpy="0 0 0"/><geometry><box size="0.22 0.14 0.03"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.09" rpy="0 0 0"/><geometry><box size="0.22 0.14 0.03"/></geometry></collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_link"/><child link="l_foot"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="100" velocity="5"/>
  </joint>
  <link name="l_shoulder_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.4"/><inertia ixx="0.000326667" ixy="-3.1340219e-20" ixz="-1.35525272e-20" iyy="0.000326667" iyz="0" izz="0.000326667"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.07"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="l_shoulder_link"/><origin xyz="0 0.19 0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="40" velocity="4"/>
  </joint>
  <link name="l_upper_arm">
    <inertial><origin xyz="0 0 -0.125" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.0103479983" ixy="-0.000787083427" ixz="0.00266375864" iyy="0.0105335382" iyz="0.00236823261" izz="0.0032183935"/></inertial>
    <visual><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.25"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.25"/></geometry></collision>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_link"/><child link="l_upper_arm"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2" upper="1.8" effort="40" velocity="4"/>
  </joint>
  <link name="l_forearm">
    <inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.00764860191" ixy="-3.77265381e-06" ixz="-9.70613612e-05" iyy="0.00763981973" iyz="-0.000261914028" izz="0.000911578359"/></inertial>
    <visual><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><box size="0.06 0.06 0.24"/></geometry><material name="left"><color rgba="0.35 0.55 0.85 1"/></material></visual>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><box size="0.06 0.06 0.24"/></geometry></collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/><child link="l_forearm"/><origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="0" effort="30" velocity="4"/>
  </joint>
  <link name="r_hip_yaw_link">
    <inertial><origin xyz="0 0 -0.03" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.000425362844" ixy="1.85061769e-06" ixz="4.47531447e-06" iyy="0.000434438719" iyz="2.28254803e-05" izz="0.000480198436"/></inertial>
    <visual><origin xyz="0 0 -0.03" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.06"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="pelvis"/><child link="r_hip_yaw_link"/><origin xyz="0 -0.1 -0.06" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785" upper="0.52" effort="80" velocity="4"/>
  </joint>
  <link name="r_hip_roll_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.00049" ixy="-6.77626358e-21" ixz="-2.71050543e-20" iyy="0.00049" iyz="-1.35525272e-20" izz="0.00049"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.07"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_yaw_link"/><child link="r_hip_roll_link"/><origin xyz="0 0 -0.06" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.35" effort="150" velocity="4"/>
  </joint>
  <link name="r_thigh">
    <inertial><origin xyz="0 0 -0.17" rpy="0 0 0"/><mass value="5"/><inertia ixx="0.0503940224" ixy="0.00250659705" ixz="-0.00858624305" iyy="0.0497637589" iyz="0.0115273072" izz="0.0145921487"/></inertial>
    <visual><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><box size="0.11 0.1 0.34"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><box size="0.11 0.1 0.34"/></geometry></collision>
  </link>
  <joint name="r_hip_pitch" type="revolute">
    <parent link="r_hip_roll_link"/><child link="r_thigh"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="0.7" effort="200" velocity="5"/>
  </joint>
  <link name="r_shank">
    <inertial><origin xyz="0 0 -0.17" rpy="0 0 0"/><mass value="3.5"/><inertia ixx="0.0358052647" ixy="-0.000549509719" ixz="-0.00286566209" iyy="0.0349768923" iyz="-0.00574847217" izz="0.00610124293"/></inertial>
    <visual><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><box size="0.09 0.09 0.34"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.17" rpy="0 0 0"/><geometry><box size="0.09 0.09 0.34"/></geometry></collision>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh"/><child link="r_shank"/><origin xyz="0 0 -0.34" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.4" effort="250" velocity="6"/>
  </joint>
  <link name="r_ankle_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.00018" ixy="1.27054942e-20" ixz="-3.38813179e-21" iyy="0.00018" iyz="-1.35525272e-20" izz="0.00018"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.06 0.06 0.06"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank"/><child link="r_ankle_link"/><origin xyz="0 0 -0.34" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="0.8" effort="150" velocity="5"/>
  </joint>
  <link name="r_foot">
    <inertial><origin xyz="0 0 -0.09" rpy="0 0 0"/><mass value="1.4"/><inertia ixx="0.00296695118" ixy="0.000662140918" ixz="0.00126808384" iyy="0.00576721535" iyz="-0.000913962312" izz="0.00734250347"/></inertial>
    <visual><origin xyz="0 0 -0.09" rpy="0 0 0"/><geometry><box size="0.22 0.14 0.03"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.09" rpy="0 0 0"/><geometry><box size="0.22 0.14 0.03"/></geometry></collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_link"/><child link="r_foot"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="0.6" effort="100" velocity="5"/>
  </joint>
  <link name="r_shoulder_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.4"/><inertia ixx="0.000326667" ixy="-2.54109884e-21" ixz="0" iyy="0.000326667" iyz="-6.77626358e-21" izz="0.000326667"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.07"/></geometry><material name="joint"><color rgba="0.25 0.25 0.3 1"/></material></visual>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="torso"/><child link="r_shoulder_link"/><origin xyz="0 -0.19 0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="40" velocity="4"/>
  </joint>
  <link name="r_upper_arm">
    <inertial><origin xyz="0 0 -0.125" rpy="0 0 0"/><mass value="2"/><inertia ixx="0.0108128804" ixy="0.000516682864" ixz="0.0018953368" iyy="0.0105983125" iyz="-0.00232931121" izz="0.00268873709"/></inertial>
    <visual><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.25"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.125" rpy="0 0 0"/><geometry><box size="0.07 0.07 0.25"/></geometry></collision>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_link"/><child link="r_upper_arm"/><origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.8" upper="0.2" effort="40" velocity="4"/>
  </joint>
  <link name="r_forearm">
    <inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.00731805282" ixy="-0.000294720596" ixz="-0.0014295434" iyy="0.00738833117" iyz="-0.00126922566" izz="0.00149361601"/></inertial>
    <visual><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><box size="0.06 0.06 0.24"/></geometry><material name="right"><color rgba="0.35 0.7 0.4 1"/></material></visual>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><box size="0.06 0.06 0.24"/></geometry></collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/><child link="r_forearm"/><origin xyz="0 0 -0.25" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.3" upper="0" effort="30" velocity="4"/>
  </joint>
</robot>
