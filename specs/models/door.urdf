<?xml version="1.0"?>
<!-- A door in its frame. Origin on the floor at the hinge side of the doorway; x along the doorway,
     y out of the door on the side it opens to (the handle's side), z up.
     Frame: two 0.05 x 0.05 x 0.78 posts and a lintel around a 0.5 m wide, 0.73 m tall opening.
     Leaf: 0.49 x 0.02 x 0.70 on the revolute joint `hinge` (axis z, 0 = closed, 1.7 rad = open
     towards +y), with a vertical bar handle 0.43 m from the hinge, 0.37 m above the floor. -->
<robot name="door">
  <material name="grey"><color rgba="0.5 0.5 0.55 1"/></material>
  <material name="oak"><color rgba="0.7 0.55 0.35 1"/></material>
  <material name="steel"><color rgba="0.8 0.8 0.85 1"/></material>
  <link name="frame">
    <inertial>
      <origin xyz="0.25 0 0.5" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="1.0" ixy="0" ixz="0" iyy="1.0" iyz="0" izz="0.5"/>
    </inertial>
    <visual>
      <origin xyz="-0.03 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.78"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.03 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.78"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.53 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.78"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.53 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.78"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.25 0 0.755" rpy="0 0 0"/>
      <geometry><box size="0.61 0.05 0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.25 0 0.755" rpy="0 0 0"/>
      <geometry><box size="0.61 0.05 0.05"/></geometry>
    </collision>
  </link>
  <!-- The hinge runs along the leaf's +y face at its hinge edge, so the leaf swings clear of the post. -->
  <joint name="hinge" type="revolute">
    <origin xyz="0 0.01 0.02" rpy="0 0 0"/>
    <parent link="frame"/>
    <child link="leaf"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.7" effort="10" velocity="1"/>
  </joint>
  <link name="leaf">
    <inertial>
      <origin xyz="0.25 -0.01 0.35" rpy="0 0 0"/>
      <mass value="2"/>
      <!-- m (b^2 + c^2) / 12 for a 0.49 x 0.02 x 0.70 box -->
      <inertia ixx="0.0817" ixy="0" ixz="0" iyy="0.1217" iyz="0" izz="0.0401"/>
    </inertial>
    <visual>
      <origin xyz="0.25 -0.01 0.35" rpy="0 0 0"/>
      <geometry><box size="0.49 0.02 0.7"/></geometry>
      <material name="oak"/>
    </visual>
    <collision>
      <origin xyz="0.25 -0.01 0.35" rpy="0 0 0"/>
      <geometry><box size="0.49 0.02 0.7"/></geometry>
    </collision>
  </link>
  <!-- The bar's axis, 5 cm out of the leaf's +y face. -->
  <joint name="bar_joint" type="fixed">
    <origin xyz="0.43 0.05 0.35" rpy="0 0 0"/>
    <parent link="leaf"/>
    <child link="bar"/>
  </joint>
  <link name="bar">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="1.2e-4" ixy="0" ixz="0" iyy="1.2e-4" iyz="0" izz="5e-6"/>
    </inertial>
    <!-- bar: radius 0.01, 0.12 long, vertical -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.12"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.01" length="0.12"/></geometry>
    </collision>
    <!-- two standoffs from the leaf's face (y = -0.05) to the bar (y = -0.01) -->
    <visual>
      <origin xyz="0 -0.03 0.05" rpy="0 0 0"/>
      <geometry><box size="0.015 0.04 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 -0.03 0.05" rpy="0 0 0"/>
      <geometry><box size="0.015 0.04 0.015"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.03 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.015 0.04 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 -0.03 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.015 0.04 0.015"/></geometry>
    </collision>
  </link>
</robot>
