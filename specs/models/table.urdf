<?xml version="1.0"?>
<!-- A table: a 0.8 m (x) by 1.2 m (y) top whose upper face is at z = 0.75 m, on four box legs.
     Origin on the floor under the centre of the top; z up. -->
<robot name="table">
  <material name="wood"><color rgba="0.6 0.45 0.3 1"/></material>
  <link name="table">
    <inertial>
      <origin xyz="0 0 0.5" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="3.0" ixy="0" ixz="0" iyy="1.6" iyz="0" izz="3.4"/>
    </inertial>
    <!-- top: 0.8 x 1.2 x 0.04, upper face at z = 0.75 -->
    <visual>
      <origin xyz="0 0 0.73" rpy="0 0 0"/>
      <geometry><box size="0.8 1.2 0.04"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.73" rpy="0 0 0"/>
      <geometry><box size="0.8 1.2 0.04"/></geometry>
    </collision>
    <!-- legs: 0.05 x 0.05 x 0.71, from the floor to the underside of the top -->
    <visual>
      <origin xyz="0.35 0.55 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0.35 0.55 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.35 0.55 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="-0.35 0.55 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.35 -0.55 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0.35 -0.55 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.35 -0.55 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="-0.35 -0.55 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
  </link>
</robot>
