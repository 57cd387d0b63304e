<?xml version="1.0"?>
<!-- A door for the apartment's doorway (1.0 x 2.1 m in the wall): a frame bolted to the world and a
     0.89 x 2.03 m leaf on the revolute joint `hinge` with a vertical bar handle at 1.0 m.
     Origin on the floor at the hinge side of the clear opening (0.9 m wide), on the wall's mid-plane;
     x along the doorway towards the latch, y out of the wall on the side the door opens to (where its
     handle is), z up. The wall is y in [-0.05, 0.05] -->
<robot name="apartment_door">
  <material name="grey"><color rgba="0.5 0.5 0.55 1"/></material>
  <material name="oak"><color rgba="0.7 0.55 0.35 1"/></material>
  <material name="steel"><color rgba="0.8 0.8 0.85 1"/></material>
  <!-- the door frame: two posts and a lintel filling the wall's doorway -->
  <link name="frame">
    <inertial>
      <origin xyz="0.45 0 1.23088" rpy="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="13.6861" ixy="0" ixz="-1.24036e-15" iyy="19.5979" iyz="0" izz="5.96176"/>
    </inertial>
    <!-- hinge-side post -->
    <visual>
      <origin xyz="-0.025 0 1.05" rpy="0 0 0"/>
      <geometry><box size="0.05 0.1 2.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="-0.025 0 1.05" rpy="0 0 0"/>
      <geometry><box size="0.05 0.1 2.1"/></geometry>
    </collision>
    <!-- latch-side post -->
    <visual>
      <origin xyz="0.925 0 1.05" rpy="0 0 0"/>
      <geometry><box size="0.05 0.1 2.1"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.925 0 1.05" rpy="0 0 0"/>
      <geometry><box size="0.05 0.1 2.1"/></geometry>
    </collision>
    <!-- lintel -->
    <visual>
      <origin xyz="0.45 0 2.075" rpy="0 0 0"/>
      <geometry><box size="0.9 0.1 0.05"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.45 0 2.075" rpy="0 0 0"/>
      <geometry><box size="0.9 0.1 0.05"/></geometry>
    </collision>
  </link>
  <!-- the hinge runs up the leaf's opening-side face at its hinge edge (y = 0.05, the wall's face), so the leaf swings clear of the post: 0 closed, 1.7 rad open towards +y -->
  <joint name="hinge" type="revolute">
    <origin xyz="0 0.05 0" rpy="0 0 0"/>
    <parent link="frame"/>
    <child link="leaf"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.7" effort="50" velocity="1"/>
  </joint>
  <!-- the leaf: 0.89 x 0.04 x 2.03, 5 mm from the posts, 1 cm above the floor and under the lintel; in the leaf frame its room-side face is y = 0 -->
  <link name="leaf">
    <inertial>
      <origin xyz="0.45 -0.02 1.025" rpy="0 0 0"/>
      <mass value="20"/>
      <inertia ixx="6.87083" ixy="0" ixz="0" iyy="8.18833" iyz="0" izz="1.32283"/>
    </inertial>
    <visual>
      <origin xyz="0.45 -0.02 1.025" rpy="0 0 0"/>
      <geometry><box size="0.89 0.04 2.03"/></geometry>
      <material name="oak"/>
    </visual>
    <collision>
      <origin xyz="0.45 -0.02 1.025" rpy="0 0 0"/>
      <geometry><box size="0.89 0.04 2.03"/></geometry>
    </collision>
  </link>
  <!-- the bar 0.82 m from the hinge (7.5 cm from the leaf's edge), its middle 1.0 m above the floor -->
  <joint name="bar_joint" type="fixed">
    <origin xyz="0.82 0.06 1" rpy="0 0 0"/>
    <parent link="leaf"/>
    <child link="bar"/>
  </joint>
  <!-- the handle: a vertical bar (radius 0.012, 0.25 long) whose axis is 6 cm out of the leaf's face, on two standoffs; link origin on the bar's axis at its middle -->
  <link name="bar">
    <inertial>
      <origin xyz="0 -0.00912491 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00202563" ixy="0" ixz="0" iyy="0.00193999" iyz="0" izz="0.000106829"/>
    </inertial>
    <!-- bar -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.25"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.25"/></geometry>
    </collision>
    <!-- upper standoff, from the leaf's face to the bar -->
    <visual>
      <origin xyz="0 -0.036 0.1" rpy="0 0 0"/>
      <geometry><box size="0.02 0.048 0.02"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 -0.036 0.1" rpy="0 0 0"/>
      <geometry><box size="0.02 0.048 0.02"/></geometry>
    </collision>
    <!-- lower standoff -->
    <visual>
      <origin xyz="0 -0.036 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.02 0.048 0.02"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 -0.036 -0.1" rpy="0 0 0"/>
      <geometry><box size="0.02 0.048 0.02"/></geometry>
    </collision>
  </link>
</robot>
