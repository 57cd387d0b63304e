<?xml version="1.0"?>
<!-- A cabinet with a drawer: a 0.6 x 0.5 x 0.8 m carcass bolted to the world and a drawer on the prismatic
     joint `slide` (0 .. 0.35 m) with a horizontal bar handle at 0.69 m; the drawer's inside bottom
     (0.52 x 0.35 m, at z = 0.625 when closed) is the link `drawer_bottom`, which moves with the drawer.
     Origin on the floor under the carcass's centre; x across its width, y out of its front (the way the
     drawer opens), z up. The carcass is y in [-0.25, 0.25] -->
<robot name="cabinet">
  <material name="white"><color rgba="0.9 0.9 0.88 1"/></material>
  <material name="steel"><color rgba="0.8 0.8 0.85 1"/></material>
  <!-- the carcass: 0.6 (x) by 0.5 (y) by 0.8 m, open at the front above z = 0.6 for the drawer -->
  <link name="body">
    <inertial>
      <origin xyz="0 -0.00979878 0.354997" rpy="0 0 0"/>
      <mass value="25"/>
      <inertia ixx="2.70638" ixy="0" ixz="0" iyy="3.03502" iyz="0.0796158" izz="1.82376"/>
    </inertial>
    <!-- top -->
    <visual>
      <origin xyz="0 0 0.79" rpy="0 0 0"/>
      <geometry><box size="0.6 0.5 0.02"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.79" rpy="0 0 0"/>
      <geometry><box size="0.6 0.5 0.02"/></geometry>
    </collision>
    <!-- left side -->
    <visual>
      <origin xyz="-0.29 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.02 0.5 0.78"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.29 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.02 0.5 0.78"/></geometry>
    </collision>
    <!-- right side -->
    <visual>
      <origin xyz="0.29 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.02 0.5 0.78"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.29 0 0.39" rpy="0 0 0"/>
      <geometry><box size="0.02 0.5 0.78"/></geometry>
    </collision>
    <!-- back -->
    <visual>
      <origin xyz="0 -0.24 0.39" rpy="0 0 0"/>
      <geometry><box size="0.56 0.02 0.78"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 -0.24 0.39" rpy="0 0 0"/>
      <geometry><box size="0.56 0.02 0.78"/></geometry>
    </collision>
    <!-- plinth -->
    <visual>
      <origin xyz="0 0.01 0.025" rpy="0 0 0"/>
      <geometry><box size="0.56 0.48 0.05"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0.01 0.025" rpy="0 0 0"/>
      <geometry><box size="0.56 0.48 0.05"/></geometry>
    </collision>
    <!-- front of the lower cupboard -->
    <visual>
      <origin xyz="0 0.24 0.315" rpy="0 0 0"/>
      <geometry><box size="0.56 0.02 0.53"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0.24 0.315" rpy="0 0 0"/>
      <geometry><box size="0.56 0.02 0.53"/></geometry>
    </collision>
    <!-- shelf under the drawer -->
    <visual>
      <origin xyz="0 0 0.59" rpy="0 0 0"/>
      <geometry><box size="0.56 0.46 0.02"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.59" rpy="0 0 0"/>
      <geometry><box size="0.56 0.46 0.02"/></geometry>
    </collision>
  </link>
  <!-- 0 closed .. 0.35 m pulled out towards +y (the back stays 3 cm inside the carcass) -->
  <joint name="slide" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="body"/>
    <child link="drawer"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.35" effort="100" velocity="0.5"/>
  </joint>
  <!-- the drawer (closed): a 0.55 x 0.17 front flush with the carcass, 5 mm from its sides, shelf and top; sides and back 0.13 high, 1 cm above the shelf -->
  <link name="drawer">
    <inertial>
      <origin xyz="0 0.123634 0.684558" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0741758" ixy="0" ixz="0" iyy="0.117195" iyz="-0.0018939" izz="0.179695"/>
    </inertial>
    <!-- front -->
    <visual>
      <origin xyz="0 0.24 0.69" rpy="0 0 0"/>
      <geometry><box size="0.55 0.02 0.17"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0.24 0.69" rpy="0 0 0"/>
      <geometry><box size="0.55 0.02 0.17"/></geometry>
    </collision>
    <!-- left side -->
    <visual>
      <origin xyz="-0.265 0.05 0.675" rpy="0 0 0"/>
      <geometry><box size="0.01 0.36 0.13"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.265 0.05 0.675" rpy="0 0 0"/>
      <geometry><box size="0.01 0.36 0.13"/></geometry>
    </collision>
    <!-- right side -->
    <visual>
      <origin xyz="0.265 0.05 0.675" rpy="0 0 0"/>
      <geometry><box size="0.01 0.36 0.13"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.265 0.05 0.675" rpy="0 0 0"/>
      <geometry><box size="0.01 0.36 0.13"/></geometry>
    </collision>
    <!-- back -->
    <visual>
      <origin xyz="0 -0.125 0.6825" rpy="0 0 0"/>
      <geometry><box size="0.52 0.01 0.115"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 -0.125 0.6825" rpy="0 0 0"/>
      <geometry><box size="0.52 0.01 0.115"/></geometry>
    </collision>
  </link>
  <joint name="drawer_bottom_joint" type="fixed">
    <origin xyz="0 0.055 0.625" rpy="0 0 0"/>
    <parent link="drawer"/>
    <child link="drawer_bottom"/>
  </joint>
  <!-- the drawer's bottom panel, its own link so that its inside face is a contact surface (affordances/cabinet.yaml: `inside`); link origin at the centre of that face -->
  <link name="drawer_bottom">
    <inertial>
      <origin xyz="0 0 -0.0075" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.0102271" ixy="0" ixz="0" iyy="0.0225521" iyz="0" izz="0.0327417"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0075" rpy="0 0 0"/>
      <geometry><box size="0.52 0.35 0.015"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0075" rpy="0 0 0"/>
      <geometry><box size="0.52 0.35 0.015"/></geometry>
    </collision>
  </link>
  <!-- the bar's middle 0.69 m above the floor, in front of the drawer front's centre -->
  <joint name="drawer_handle_joint" type="fixed">
    <origin xyz="0 0.3 0.69" rpy="0 0 0"/>
    <parent link="drawer"/>
    <child link="drawer_handle"/>
  </joint>
  <!-- the handle: a horizontal bar (radius 0.012, 0.3 long) whose axis is 5 cm out of the drawer's front, on two standoffs; link origin on the bar's axis at its middle -->
  <link name="drawer_handle">
    <inertial>
      <origin xyz="0 -0.00567312 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="4.61255e-05" ixy="0" ixz="0" iyy="0.00176087" iyz="0" izz="0.00179279"/>
    </inertial>
    <!-- bar -->
    <visual>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.012" length="0.3"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5708 0"/>
      <geometry><cylinder radius="0.012" length="0.3"/></geometry>
    </collision>
    <!-- left standoff, from the front to the bar -->
    <visual>
      <origin xyz="-0.12 -0.031 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.038 0.02"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-0.12 -0.031 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.038 0.02"/></geometry>
    </collision>
    <!-- right standoff -->
    <visual>
      <origin xyz="0.12 -0.031 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.038 0.02"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.12 -0.031 0" rpy="0 0 0"/>
      <geometry><box size="0.02 0.038 0.02"/></geometry>
    </collision>
  </link>
</robot>
