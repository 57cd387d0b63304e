<?xml version="1.0"?>
<!-- A carton 4 x 4 cm and 14 cm tall, 0.15 kg; origin at its centre (the shelf family's object: tall enough
     that the UR5 gripper takes it from the side with its wrist clear of the board it stands on). -->
<robot name="carton">
  <material name="red"><color rgba="0.8 0.2 0.15 1"/></material>
  <link name="carton">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.15"/>
      <!-- m (a^2 + h^2) / 12 about x and y, m (a^2 + a^2) / 12 about z; a = 0.04, h = 0.14 m -->
      <inertia ixx="2.65e-4" ixy="0" ixz="0" iyy="2.65e-4" iyz="0" izz="4e-5"/>
    </inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.04 0.04 0.14"/></geometry><material name="red"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.04 0.04 0.14"/></geometry></collision>
  </link>
</robot>
