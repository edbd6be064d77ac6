<?xml version="1.0"?>
<!-- BeyondCSe simulated arm: a 6-DoF arm with the kinematic figures of the
     ROBOTIS OMY-F3M (joint offsets, axes, limits), a parallel-jaw gripper with
     two prismatic fingers (stroke like the RH-P12-RN: 0 to 106 mm), and a
     RealSense D435i on a wrist bracket. Written for this project; collision
     geometry is primitives sized to the bounding boxes of the OMY-F3M links.

     Frames a stage cares about:
       link0                       robot base (z up)
       end_effector_flange_link    tool flange (approach along its -y)
       end_effector_link           OMY-F3M TCP, 0.141 m along the flange's -y
       grasp_link                  grasp frame: same origin as end_effector_link,
                                   z = approach, y = finger closing axis
       camera_color_optical_frame  D435i colour optical frame (z forward, x right, y down) -->
<robot name="bcse_arm">
  <material name="grey"><color rgba="0.2 0.2 0.2 1"/></material>
  <material name="silver"><color rgba="0.7 0.7 0.7 1"/></material>

  <link name="link0">
    <visual><origin xyz="0 0 0.055"/><geometry><cylinder radius="0.08" length="0.11"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.055"/><geometry><cylinder radius="0.08" length="0.11"/></geometry></collision>
    <inertial><origin xyz="-0.004 0.0013 0.055"/><mass value="1.5287"/>
      <inertia ixx="0.00464" ixy="0" ixz="0" iyy="0.00497" iyz="0" izz="0.00641"/></inertial>
  </link>

  <joint name="joint1" type="revolute">
    <parent link="link0"/><child link="link1"/>
    <origin xyz="0 0 0.1715" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307" upper="6.283185307" velocity="4.8" effort="1000"/>
  </joint>
  <link name="link1">
    <collision><origin xyz="0 -0.01025 0.00155"/><geometry><box size="0.087 0.1075 0.1271"/></geometry></collision>
    <inertial><origin xyz="0 -0.0055 -0.0159"/><mass value="2.0649"/>
      <inertia ixx="0.00303" ixy="0" ixz="0" iyy="0.00273" iyz="0" izz="0.00228"/></inertial>
  </link>

  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0 -0.1215 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307" upper="6.283185307" velocity="4.8" effort="1000"/>
  </joint>
  <link name="link2">
    <collision><origin xyz="0 -0.00155 0.121"/><geometry><box size="0.087 0.1271 0.329"/></geometry></collision>
    <inertial><origin xyz="0 0.0162 0.1036"/><mass value="3.6795"/>
      <inertia ixx="0.0517" ixy="0" ixz="0" iyy="0.0504" iyz="0" izz="0.0045"/></inertial>
  </link>

  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0 0 0.247" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307" upper="6.283185307" velocity="4.8" effort="1000"/>
  </joint>
  <link name="link3">
    <collision><origin xyz="0 0.1182 0.10975"/><geometry><box size="0.077 0.1224 0.2965"/></geometry></collision>
    <inertial><origin xyz="0 0.1072 0.1412"/><mass value="2.3866"/>
      <inertia ixx="0.0227" ixy="0" ixz="0" iyy="0.0219" iyz="0" izz="0.00278"/></inertial>
  </link>

  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0 0.1215 0.2195" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307" upper="6.283185307" velocity="4.8" effort="1000"/>
  </joint>
  <link name="link4">
    <collision><origin xyz="0 -0.103 0.0033"/><geometry><box size="0.077 0.097 0.1174"/></geometry></collision>
    <inertial><origin xyz="0 -0.1075 0.0191"/><mass value="1.4002"/>
      <inertia ixx="0.00175" ixy="0" ixz="0" iyy="0.00157" iyz="0" izz="0.00122"/></inertial>
  </link>

  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0 -0.113 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.283185307" upper="6.283185307" velocity="4.8" effort="1000"/>
  </joint>
  <link name="link5">
    <collision><origin xyz="0 -0.0033 0.1055"/><geometry><box size="0.077 0.1174 0.097"/></geometry></collision>
    <inertial><origin xyz="0 -0.0191 0.11"/><mass value="1.4002"/>
      <inertia ixx="0.00175" ixy="0" ixz="0" iyy="0.00122" iyz="0" izz="0.00157"/></inertial>
  </link>

  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0 0 0.1155" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.283185307" upper="6.283185307" velocity="4.8" effort="1000"/>
  </joint>
  <link name="link6">
    <collision><origin xyz="-0.0024 -0.08 0.03325"/><geometry><box size="0.0798 0.046 0.1415"/></geometry></collision>
    <inertial><origin xyz="0 -0.0806 0.0093"/><mass value="0.4002"/>
      <inertia ixx="0.00057" ixy="0" ixz="0" iyy="0.00063" iyz="0" izz="0.0002"/></inertial>
  </link>

  <joint name="end_effector_flange_joint" type="fixed">
    <parent link="link6"/><child link="end_effector_flange_link"/>
    <origin xyz="0 -0.103 0" rpy="0 0 0"/>
  </joint>
  <link name="end_effector_flange_link">
    <collision><origin xyz="0 -0.00575 0" rpy="1.5707963268 0 0"/><geometry><cylinder radius="0.024" length="0.0115"/></geometry></collision>
  </link>

  <joint name="end_effector_joint" type="fixed">
    <parent link="end_effector_flange_link"/><child link="end_effector_link"/>
    <origin xyz="0 -0.141 0" rpy="0 0 0"/>
  </joint>
  <link name="end_effector_link"/>

  <!-- Gripper: z = approach (flange -y), y = closing axis (flange -x). -->
  <joint name="gripper_mount_joint" type="fixed">
    <parent link="end_effector_flange_link"/><child link="gripper_base"/>
    <origin xyz="0 -0.006 0" rpy="1.5707963268 -1.5707963268 0"/>
  </joint>
  <link name="gripper_base">
    <collision><origin xyz="0 0 0.0325"/><geometry><box size="0.054 0.08 0.065"/></geometry></collision>
    <inertial><origin xyz="0 0 0.032"/><mass value="0.236"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial>
  </link>

  <joint name="grasp_joint" type="fixed">
    <parent link="gripper_base"/><child link="grasp_link"/>
    <origin xyz="0 0 0.135" rpy="0 0 0"/>
  </joint>
  <link name="grasp_link"/>

  <!-- Each finger slides out by half the opening; its inner face is at +-q. -->
  <joint name="gripper_finger_joint" type="prismatic">
    <parent link="gripper_base"/><child link="gripper_finger_r"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.053" velocity="0.1" effort="50"/>
  </joint>
  <link name="gripper_finger_r">
    <collision><origin xyz="0 0.005 0.113"/><geometry><box size="0.026 0.01 0.096"/></geometry></collision>
    <inertial><origin xyz="0 0.005 0.113"/><mass value="0.068"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>
  <joint name="gripper_finger_l_joint" type="prismatic">
    <parent link="gripper_base"/><child link="gripper_finger_l"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.053" velocity="0.1" effort="50"/>
    <mimic joint="gripper_finger_joint" multiplier="1" offset="0"/>
  </joint>
  <link name="gripper_finger_l">
    <collision><origin xyz="0 -0.005 0.113"/><geometry><box size="0.026 0.01 0.096"/></geometry></collision>
    <inertial><origin xyz="0 -0.005 0.113"/><mass value="0.068"/>
      <inertia ixx="0.00001" ixy="0" ixz="0" iyy="0.00001" iyz="0" izz="0.00001"/></inertial>
  </link>

  <!-- Wrist camera: a bracket on the flange carries a D435i above the gripper
       (flange +z), looking along the approach direction. -->
  <joint name="camera_mount_joint" type="fixed">
    <parent link="end_effector_flange_link"/><child link="camera_bracket"/>
    <origin xyz="0 -0.04 0.037" rpy="0 0 0"/>
  </joint>
  <link name="camera_bracket">
    <collision><origin xyz="0 0 0"/><geometry><box size="0.03 0.02 0.02"/></geometry></collision>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="camera_bracket"/><child link="camera_link"/>
    <origin xyz="0 -0.0025 0.0225" rpy="0 0 -1.5707963268"/>
  </joint>
  <!-- camera_link: x forward, y left, z up (D435i body, depth origin). -->
  <link name="camera_link">
    <visual><origin xyz="-0.0125 0.0175 0"/><geometry><box size="0.025 0.090 0.025"/></geometry><material name="silver"/></visual>
    <collision><origin xyz="-0.0125 0.0175 0"/><geometry><box size="0.025 0.090 0.025"/></geometry></collision>
  </link>
  <joint name="camera_color_joint" type="fixed">
    <parent link="camera_link"/><child link="camera_color_frame"/>
    <origin xyz="0 0.015 0" rpy="0 0 0"/>
  </joint>
  <link name="camera_color_frame"/>
  <joint name="camera_color_optical_joint" type="fixed">
    <parent link="camera_color_frame"/><child link="camera_color_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963268 0 -1.5707963268"/>
  </joint>
  <link name="camera_color_optical_frame"/>
</robot>
