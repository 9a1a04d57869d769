<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause
     ompl_portfolio test robot: a base and four links in a chain, collision geometry as primitives. -->
<robot name="boxbot">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.3 0.3 0.1"/></geometry></collision></link>
  <link name="link1"><collision><origin xyz="0 0 0.175"/><geometry><box size="0.08 0.08 0.35"/></geometry></collision>
  </link>
  <link name="link2"><collision><origin xyz="0 0 0.175"/><geometry><box size="0.08 0.08 0.35"/></geometry></collision>
  </link>
  <link name="link3"><collision><origin xyz="0 0 0.175"/><geometry><box size="0.08 0.08 0.35"/></geometry></collision>
  </link>
  <link name="link4"><collision><origin xyz="0 0 0.175"/><geometry><box size="0.08 0.08 0.35"/></geometry></collision>
    <collision><origin xyz="0 0.04 0.35" rpy="0.3 0 0.7"/><geometry><box size="0.12 0.03 0.05"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-2.9" upper="2.9" effort="1" velocity="1"/></joint>
  <joint name="joint2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.35"/><axis xyz="0 1 0"/><limit lower="-2.9" upper="2.9" effort="1" velocity="1"/></joint>
  <joint name="joint3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0 0 0.35"/><axis xyz="0 1 0"/><limit lower="-2.9" upper="2.9" effort="1" velocity="1"/></joint>
  <joint name="joint4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0 0 0.35"/><axis xyz="1 0 0"/><limit lower="-2.9" upper="2.9" effort="1" velocity="1"/></joint>
</robot>
