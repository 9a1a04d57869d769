<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause
     Fetch arm (torso + 7 arm joints) written for ompl_portfolio from the public fetch.urdf's
     kinematic numbers (joint origins, axes, limits) as tabled in manipulation.md (shared
     reference). Collision geometry is one box per link: the bounding box of the original mesh in
     the link frame (the meshes are not redistributable here), the torso's trimmed at the front
     (see there). Effort/velocity limits are placeholders: planning ignores them. -->
<robot name="fetch_arm">
  <link name="base_link">
    <collision>
      <origin xyz="-0.0005 0 0.1795" rpy="0 0 0"/>
      <geometry><box size="0.573 0.528 0.359"/></geometry>
    </collision>
  </link>
  <link name="torso_lift_link">
    <!-- The mesh's bounding box (x -0.185..0.172) contains the shoulder housing (the pan axis is at
         x 0.1195); the box stops at x 0.06, in front of which the shoulder_pan_link box starts. -->
    <collision>
      <origin xyz="-0.0625 0 0.3155" rpy="0 0 0"/>
      <geometry><box size="0.245 0.342 0.575"/></geometry>
    </collision>
  </link>
  <link name="shoulder_pan_link">
    <collision>
      <origin xyz="0.0625 -0.0115 0.036" rpy="0 0 0"/>
      <geometry><box size="0.229 0.127 0.168"/></geometry>
    </collision>
  </link>
  <link name="shoulder_lift_link">
    <collision>
      <origin xyz="0.056 0.0095 0" rpy="0 0 0"/>
      <geometry><box size="0.232 0.123 0.12"/></geometry>
    </collision>
  </link>
  <link name="upperarm_roll_link">
    <collision>
      <origin xyz="0.0685 -0.0095 0" rpy="0 0 0"/>
      <geometry><box size="0.233 0.123 0.104"/></geometry>
    </collision>
  </link>
  <link name="elbow_flex_link">
    <collision>
      <origin xyz="0.057 0.0095 0" rpy="0 0 0"/>
      <geometry><box size="0.218 0.123 0.104"/></geometry>
    </collision>
  </link>
  <link name="forearm_roll_link">
    <collision>
      <origin xyz="0.072 -0.0175 0" rpy="0 0 0"/>
      <geometry><box size="0.208 0.139 0.104"/></geometry>
    </collision>
  </link>
  <link name="wrist_flex_link">
    <collision>
      <origin xyz="0.032 0.0065 0" rpy="0 0 0"/>
      <geometry><box size="0.168 0.121 0.104"/></geometry>
    </collision>
  </link>
  <link name="wrist_roll_link">
    <collision>
      <origin xyz="-0.0015 0 0" rpy="0 0 0"/>
      <geometry><box size="0.043 0.104 0.104"/></geometry>
    </collision>
  </link>
  <link name="gripper_link">
    <collision>
      <origin xyz="-0.093 0 0" rpy="0 0 0"/>
      <geometry><box size="0.122 0.126 0.08"/></geometry>
    </collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.086875 0 0.37743" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.38615" effort="100" velocity="1"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="shoulder_pan_link"/>
    <origin xyz="0.119525 0 0.34858" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6056" upper="1.6056" effort="100" velocity="1"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_pan_link"/>
    <child link="shoulder_lift_link"/>
    <origin xyz="0.117 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.221" upper="1.518" effort="100" velocity="1"/>
  </joint>
  <joint name="upperarm_roll_joint" type="continuous">
    <parent link="shoulder_lift_link"/>
    <child link="upperarm_roll_link"/>
    <origin xyz="0.219 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="100" velocity="1"/>
  </joint>
  <joint name="elbow_flex_joint" type="revolute">
    <parent link="upperarm_roll_link"/>
    <child link="elbow_flex_link"/>
    <origin xyz="0.133 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.251" upper="2.251" effort="100" velocity="1"/>
  </joint>
  <joint name="forearm_roll_joint" type="continuous">
    <parent link="elbow_flex_link"/>
    <child link="forearm_roll_link"/>
    <origin xyz="0.197 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="100" velocity="1"/>
  </joint>
  <joint name="wrist_flex_joint" type="revolute">
    <parent link="forearm_roll_link"/>
    <child link="wrist_flex_link"/>
    <origin xyz="0.1245 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.16" upper="2.16" effort="100" velocity="1"/>
  </joint>
  <joint name="wrist_roll_joint" type="continuous">
    <parent link="wrist_flex_link"/>
    <child link="wrist_roll_link"/>
    <origin xyz="0.1385 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="100" velocity="1"/>
  </joint>
  <joint name="gripper_axis" type="fixed">
    <parent link="wrist_roll_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.16645 0 0" rpy="0 0 0"/>
  </joint>
</robot>
