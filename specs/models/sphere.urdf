<?xml version="1.0"?>
<!-- A ball of radius 2 cm (the radius of hpp-environments' construction_set/sphere.urdf, the ball of HPP's
     ur3-spheres benchmark), one link `sphere`, origin at its centre. -->
<robot name="sphere">
  <material name="red"><color rgba="0.85 0.15 0.1 1"/></material>
  <link name="sphere">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.02"/></geometry>
    </collision>
  </link>
</robot>
