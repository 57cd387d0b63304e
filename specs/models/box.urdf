<?xml version="1.0"?>
<!-- A 4 cm cube of 0.1 kg; origin at its centre. The UR5 gripper's fingers are 5.5 cm apart. -->
<robot name="box">
  <material name="red"><color rgba="0.8 0.15 0.1 1"/></material>
  <link name="box">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <!-- m s^2 / 6 for a cube of side s = 0.04 m -->
      <inertia ixx="2.667e-5" ixy="0" ixz="0" iyy="2.667e-5" iyz="0" izz="2.667e-5"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.04"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.04 0.04 0.04"/></geometry>
    </collision>
  </link>
</robot>
