<?xml version="1.0"?>
<!-- An apartment room (thesis ch. 7): a floor, four walls with a doorway, a table. Primitive shapes only.
     Origin on the floor at the room's centre; x east, y north, z up. The room's inside is x in [-2.5, 2.5],
     y in [-2, 2]; the doorway in the north wall is x in [0, 1], z in [0, 2.1] (models/apartment_door.urdf
     goes there at (0.95, 2.05, 0) rpy (0, 0, 180 deg): it opens into the room). The cabinet
     (models/cabinet.urdf) stands against the north wall at (-1.5, 1.7, 0) rpy (0, 0, 180 deg), its drawer
     opening towards -y. Every geometry here is fixed to the world: only robots, the door leaf, the drawer
     and movable objects are collision-checked against it -->
<robot name="apartment">
  <material name="tiles"><color rgba="0.75 0.72 0.68 1"/></material>
  <material name="plaster"><color rgba="0.92 0.9 0.85 1"/></material>
  <material name="wood"><color rgba="0.6 0.45 0.3 1"/></material>
  <!-- floor: one 0.1 m slab under the room and 1 m of corridor beyond the doorway; its upper face is z = 0 -->
  <link name="floor">
    <inertial>
      <origin xyz="0 0.5 -0.05" rpy="0 0 0"/>
      <mass value="2000"/>
      <inertia ixx="4508.33" ixy="0" ixz="0" iyy="4508.33" iyz="0" izz="9013.33"/>
    </inertial>
    <visual>
      <origin xyz="0 0.5 -0.05" rpy="0 0 0"/>
      <geometry><box size="5.2 5.2 0.1"/></geometry>
      <material name="tiles"/>
    </visual>
    <collision>
      <origin xyz="0 0.5 -0.05" rpy="0 0 0"/>
      <geometry><box size="5.2 5.2 0.1"/></geometry>
    </collision>
  </link>
  <joint name="walls_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="floor"/>
    <child link="walls"/>
  </joint>
  <!-- walls: 0.1 m thick, 2.5 m high around the room's inside x in [-2.5, 2.5], y in [-2, 2]; the north wall has a 1.0 x 2.1 m doorway at x in [0, 1] -->
  <link name="walls">
    <inertial>
      <origin xyz="-0.023918 -0.0980638 1.25957" rpy="0 0 0"/>
      <mass value="3000"/>
      <inertia ixx="10237.1" ixy="154.132" ixz="-15.0373" iyy="14421" iyz="-61.6529" izz="21501.1"/>
    </inertial>
    <!-- north wall, west of the doorway -->
    <visual>
      <origin xyz="-1.3 2.05 1.25" rpy="0 0 0"/>
      <geometry><box size="2.6 0.1 2.5"/></geometry>
      <material name="plaster"/>
    </visual>
    <collision>
      <origin xyz="-1.3 2.05 1.25" rpy="0 0 0"/>
      <geometry><box size="2.6 0.1 2.5"/></geometry>
    </collision>
    <!-- north wall, east of the doorway -->
    <visual>
      <origin xyz="1.8 2.05 1.25" rpy="0 0 0"/>
      <geometry><box size="1.6 0.1 2.5"/></geometry>
      <material name="plaster"/>
    </visual>
    <collision>
      <origin xyz="1.8 2.05 1.25" rpy="0 0 0"/>
      <geometry><box size="1.6 0.1 2.5"/></geometry>
    </collision>
    <!-- north wall, above the doorway -->
    <visual>
      <origin xyz="0.5 2.05 2.3" rpy="0 0 0"/>
      <geometry><box size="1 0.1 0.4"/></geometry>
      <material name="plaster"/>
    </visual>
    <collision>
      <origin xyz="0.5 2.05 2.3" rpy="0 0 0"/>
      <geometry><box size="1 0.1 0.4"/></geometry>
    </collision>
    <!-- south wall -->
    <visual>
      <origin xyz="0 -2.05 1.25" rpy="0 0 0"/>
      <geometry><box size="5.2 0.1 2.5"/></geometry>
      <material name="plaster"/>
    </visual>
    <collision>
      <origin xyz="0 -2.05 1.25" rpy="0 0 0"/>
      <geometry><box size="5.2 0.1 2.5"/></geometry>
    </collision>
    <!-- west wall -->
    <visual>
      <origin xyz="-2.55 0 1.25" rpy="0 0 0"/>
      <geometry><box size="0.1 4 2.5"/></geometry>
      <material name="plaster"/>
    </visual>
    <collision>
      <origin xyz="-2.55 0 1.25" rpy="0 0 0"/>
      <geometry><box size="0.1 4 2.5"/></geometry>
    </collision>
    <!-- east wall -->
    <visual>
      <origin xyz="2.55 0 1.25" rpy="0 0 0"/>
      <geometry><box size="0.1 4 2.5"/></geometry>
      <material name="plaster"/>
    </visual>
    <collision>
      <origin xyz="2.55 0 1.25" rpy="0 0 0"/>
      <geometry><box size="0.1 4 2.5"/></geometry>
    </collision>
  </link>
  <!-- the table stands in the room's south-west, its top spans x in [-2.1, -0.9], y in [-1.0, -0.2] -->
  <joint name="table_joint" type="fixed">
    <origin xyz="-1.5 -0.6 0" rpy="0 0 0"/>
    <parent link="floor"/>
    <child link="table"/>
  </joint>
  <!-- table: a 1.2 (x) by 0.8 (y) top whose upper face is at z = 0.75, on four legs; link origin on the floor under the top's centre -->
  <link name="table">
    <inertial>
      <origin xyz="0 0 0.671484" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="1.78692" ixy="0" ixz="0" iyy="3.47395" iyz="0" izz="4.25339"/>
    </inertial>
    <!-- top -->
    <visual>
      <origin xyz="0 0 0.73" rpy="0 0 0"/>
      <geometry><box size="1.2 0.8 0.04"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.73" rpy="0 0 0"/>
      <geometry><box size="1.2 0.8 0.04"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.55 -0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="-0.55 -0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.55 0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="-0.55 0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.55 -0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0.55 -0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.55 0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0.55 0.35 0.355" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.71"/></geometry>
    </collision>
  </link>
</robot>
