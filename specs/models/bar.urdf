<?xml version="1.0"?>
<!-- A 30 x 4 x 4 cm bar of 0.3 kg along its x axis; origin at its centre. Baxter's fingers open 5.6 cm. -->
<robot name="bar">
  <material name="green"><color rgba="0.2 0.6 0.25 1"/></material>
  <link name="bar">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <!-- m (b^2 + c^2) / 12 for a box of sides a = 0.3, b = c = 0.04 m -->
      <inertia ixx="8.0e-5" ixy="0" ixz="0" iyy="2.29e-3" iyz="0" izz="2.29e-3"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.04 0.04"/></geometry>
      <material name="green"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.3 0.04 0.04"/></geometry>
    </collision>
  </link>
</robot>
