<?xml version="1.0"?>
<!-- A kitchen of primitive shapes, laid out like hpp_tutorial's kitchen_area (the IAI kitchen map of HPP's
     pr2-manipulation-kitchen problem): its counters, cupboards, island and table transcribed as boxes (and
     the table's legs as cylinders) from kitchen_area's collision boxes, the closed drawers merged into
     each block's body, the handles kept as bars. No meshes, no walls and no floor (kitchen_area has none).
     Origin and axes are kitchen_area's, so HPP's numbers carry over: x towards the island, y along the
     counters, z up. The robot works in the aisle x in [-4.7, -2.8] between the west row (the fridge
     cupboard, y in [-3.59, -2.99]; the sink counter, y in [-5.65, -3.59]; the oven cupboard, y in
     [-6.85, -5.65]; all facing +x) and, across it, the island (y in [-7.29, -4.84], facing -x) and the
     table (top x in [-2.7, -2.1], y in [-4.77, -3.17]). Contact surfaces (bench/problems/affordances/
     kitchen.yaml, bench/hpp/models/kitchen.srdf): the table's top (z = 0.73, link table) and the sink
     counter's top (z = 0.852, link sink_block). Every geometry here is fixed to the world. -->
<robot name="kitchen">
  <material name="white"><color rgba="0.75 0.75 0.7 1"/></material>
  <material name="wood"><color rgba="0.6 0.45 0.3 1"/></material>
  <material name="steel"><color rgba="0.3 0.3 0.3 1"/></material>
  <!-- the kitchen's frame, on the floor (kitchen_area's); its link holds the west row's two tall cupboards: the fridge cupboard north of the sink counter (0.58 x 0.6 x 1.51 m, kitchen_area: fridge_block) and the oven cupboard south of it (0.58 x 1.2 x 1.51 m, kitchen_area: oven_block), both facing +x -->
  <link name="kitchen">
    <!-- mass and inertia of its shapes at a uniform 200 kg/m^3 -->
    <inertial>
      <origin xyz="-4.98948 -5.26358 0.763327" rpy="0 0 0"/>
      <mass value="311.757"/>
      <inertia ixx="693.12" ixy="4.12738" ixz="-0.671746" iyy="66.8108" iyz="0.0174761" izz="643.603"/>
    </inertial>
    <!-- fridge cupboard, body: the fridge door and drawer front (x = -4.71) up to the cupboard's top -->
    <visual>
      <origin xyz="-5 -3.29 0.83" rpy="0 0 0"/>
      <geometry><box size="0.58 0.6 1.36"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-5 -3.29 0.83" rpy="0 0 0"/>
      <geometry><box size="0.58 0.6 1.36"/></geometry>
    </collision>
    <!-- fridge cupboard, skirting, set back 7 cm -->
    <visual>
      <origin xyz="-5.035 -3.29 0.075" rpy="0 0 0"/>
      <geometry><box size="0.51 0.6 0.15"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-5.035 -3.29 0.075" rpy="0 0 0"/>
      <geometry><box size="0.51 0.6 0.15"/></geometry>
    </collision>
    <!-- fridge cupboard, fridge door handle (vertical) -->
    <visual>
      <origin xyz="-4.6475 -3.5595 0.995" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.88"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-4.6475 -3.5595 0.995" rpy="0 0 0"/>
      <geometry><box size="0.015 0.015 0.88"/></geometry>
    </collision>
    <!-- fridge cupboard, drawer handle -->
    <visual>
      <origin xyz="-4.6575 -3.29 0.4625" rpy="0 0 0"/>
      <geometry><box size="0.015 0.476 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-4.6575 -3.29 0.4625" rpy="0 0 0"/>
      <geometry><box size="0.015 0.476 0.015"/></geometry>
    </collision>
    <!-- oven cupboard, body: the oven and drawer fronts (x = -4.69) up to the cupboard's top -->
    <visual>
      <origin xyz="-4.98 -6.25 0.83" rpy="0 0 0"/>
      <geometry><box size="0.58 1.2 1.36"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-4.98 -6.25 0.83" rpy="0 0 0"/>
      <geometry><box size="0.58 1.2 1.36"/></geometry>
    </collision>
    <!-- oven cupboard, skirting, set back 7 cm -->
    <visual>
      <origin xyz="-5.015 -6.25 0.075" rpy="0 0 0"/>
      <geometry><box size="0.51 1.2 0.15"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-5.015 -6.25 0.075" rpy="0 0 0"/>
      <geometry><box size="0.51 1.2 0.15"/></geometry>
    </collision>
    <!-- oven cupboard, handle, bottom drawer -->
    <visual>
      <origin xyz="-4.6375 -6.25 0.6775" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-4.6375 -6.25 0.6775" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
    </collision>
    <!-- oven cupboard, handle, middle drawer -->
    <visual>
      <origin xyz="-4.6375 -6.25 0.8175" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-4.6375 -6.25 0.8175" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
    </collision>
    <!-- oven cupboard, handle, oven door -->
    <visual>
      <origin xyz="-4.6375 -6.25 1.4275" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-4.6375 -6.25 1.4275" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
    </collision>
    <!-- oven cupboard, handle, left cupboard (vertical) -->
    <visual>
      <origin xyz="-4.6275 -6.7 0.815" rpy="0 0 0"/>
      <geometry><box size="0.015 0.016 1.24"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-4.6275 -6.7 0.815" rpy="0 0 0"/>
      <geometry><box size="0.015 0.016 1.24"/></geometry>
    </collision>
    <!-- oven cupboard, handle, right cupboard (vertical) -->
    <visual>
      <origin xyz="-4.6275 -5.8 0.815" rpy="0 0 0"/>
      <geometry><box size="0.015 0.016 1.24"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-4.6275 -5.8 0.815" rpy="0 0 0"/>
      <geometry><box size="0.015 0.016 1.24"/></geometry>
    </collision>
  </link>
  <joint name="table_joint" type="fixed">
    <origin xyz="-2.4 -3.97 0" rpy="0 0 0"/>
    <parent link="kitchen"/>
    <child link="table"/>
  </joint>
  <!-- the pancake table: a 0.6 (x) by 1.6 (y) top whose upper face is at z = 0.73, on four legs; link origin on the floor under the top's centre (kitchen_area: pancake_table) -->
  <link name="table">
    <!-- mass and inertia of its shapes at a uniform 200 kg/m^3 -->
    <inertial>
      <origin xyz="-3.62261e-16 4.04603e-16 0.649005" rpy="0 0 0"/>
      <mass value="5.89956"/>
      <inertia ixx="1.85057" ixy="6.93889e-18" ixz="1.52656e-16" iyy="0.393299" iyz="-8.32667e-17" izz="1.91192"/>
    </inertial>
    <!-- top -->
    <visual>
      <origin xyz="0 0 0.7175" rpy="0 0 0"/>
      <geometry><box size="0.6 1.6 0.025"/></geometry>
      <material name="wood"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.7175" rpy="0 0 0"/>
      <geometry><box size="0.6 1.6 0.025"/></geometry>
    </collision>
    <!-- leg 1 -->
    <visual>
      <origin xyz="0.275 -0.775 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.7"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.275 -0.775 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.7"/></geometry>
    </collision>
    <!-- leg 2 -->
    <visual>
      <origin xyz="-0.275 -0.775 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.7"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-0.275 -0.775 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.7"/></geometry>
    </collision>
    <!-- leg 3 -->
    <visual>
      <origin xyz="0.275 0.775 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.7"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.275 0.775 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.7"/></geometry>
    </collision>
    <!-- leg 4 -->
    <visual>
      <origin xyz="-0.275 0.775 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.7"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-0.275 0.775 0.35" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.7"/></geometry>
    </collision>
  </link>
  <joint name="sink_block_joint" type="fixed">
    <origin xyz="-5 -4.62 0" rpy="0 0 0"/>
    <parent link="kitchen"/>
    <child link="sink_block"/>
  </joint>
  <!-- the sink counter against the west side: 0.58 (x) by 2.06 (y), its white top at z = 0.852, drawer fronts facing +x, the sink's basin a 5 mm slab on the top; link origin on the floor under the top's centre (kitchen_area: sink_block) -->
  <link name="sink_block">
    <!-- mass and inertia of its shapes at a uniform 200 kg/m^3 -->
    <inertial>
      <origin xyz="-0.00327298 0.000470301 0.433279" rpy="0 0 0"/>
      <mass value="200.521"/>
      <inertia ixx="82.3459" ixy="0.007011" ixz="-0.285719" iyy="17.394" iyz="-0.050292" izz="76.0064"/>
    </inertial>
    <!-- body: the drawer fronts (x = -4.71) up to the white top (z = 0.852) -->
    <visual>
      <origin xyz="0 0 0.476" rpy="0 0 0"/>
      <geometry><box size="0.58 2.06 0.752"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.476" rpy="0 0 0"/>
      <geometry><box size="0.58 2.06 0.752"/></geometry>
    </collision>
    <!-- skirting, set back 7 cm -->
    <visual>
      <origin xyz="-0.035 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.51 2 0.1"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.035 0 0.05" rpy="0 0 0"/>
      <geometry><box size="0.51 2 0.1"/></geometry>
    </collision>
    <!-- the sink's basin -->
    <visual>
      <origin xyz="0.005 0.455 0.8535" rpy="0 0 0"/>
      <geometry><box size="0.5 0.86 0.003"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.005 0.455 0.8535" rpy="0 0 0"/>
      <geometry><box size="0.5 0.86 0.003"/></geometry>
    </collision>
    <!-- handle, column 1 bottom drawer -->
    <visual>
      <origin xyz="0.3425 -0.6 0.3375" rpy="0 0 0"/>
      <geometry><box size="0.015 0.71 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.3425 -0.6 0.3375" rpy="0 0 0"/>
      <geometry><box size="0.015 0.71 0.015"/></geometry>
    </collision>
    <!-- handle, column 1 middle drawer -->
    <visual>
      <origin xyz="0.3425 -0.6 0.6275" rpy="0 0 0"/>
      <geometry><box size="0.015 0.71 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.3425 -0.6 0.6275" rpy="0 0 0"/>
      <geometry><box size="0.015 0.71 0.015"/></geometry>
    </collision>
    <!-- handle, column 1 top drawer -->
    <visual>
      <origin xyz="0.3425 -0.6 0.7675" rpy="0 0 0"/>
      <geometry><box size="0.015 0.71 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.3425 -0.6 0.7675" rpy="0 0 0"/>
      <geometry><box size="0.015 0.71 0.015"/></geometry>
    </collision>
    <!-- handle, column 2 -->
    <visual>
      <origin xyz="0.3425 0.1 0.7675" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.3425 0.1 0.7675" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
    </collision>
    <!-- handle, column 3 bottom drawer -->
    <visual>
      <origin xyz="0.3425 0.7 0.6275" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.3425 0.7 0.6275" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
    </collision>
    <!-- handle, column 3 top drawer -->
    <visual>
      <origin xyz="0.3425 0.7 0.7675" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="0.3425 0.7 0.7675" rpy="0 0 0"/>
      <geometry><box size="0.015 0.51 0.015"/></geometry>
    </collision>
  </link>
  <joint name="island_joint" type="fixed">
    <origin xyz="-2.4 -6.065 0" rpy="0 0 0"/>
    <parent link="kitchen"/>
    <child link="island"/>
  </joint>
  <!-- the island counter facing the sink counter across the room: a 0.8 x 2.45 m top at z = 0.852 over a 0.58 x 2.26 m body, drawer fronts facing -x, a stove slab on its top (kitchen_area: island_block) -->
  <link name="island">
    <!-- mass and inertia of its shapes at a uniform 200 kg/m^3 -->
    <inertial>
      <origin xyz="0.0103926 -0.00530327 0.440412" rpy="0 0 0"/>
      <mass value="224.274"/>
      <inertia ixx="109.593" ixy="-0.000806283" ixz="0.194514" iyy="20.1812" iyz="0.0291958" izz="102.407"/>
    </inertial>
    <!-- top, overhanging the body -->
    <visual>
      <origin xyz="-0.0005 0 0.836" rpy="0 0 0"/>
      <geometry><box size="0.801 2.45 0.032"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="-0.0005 0 0.836" rpy="0 0 0"/>
      <geometry><box size="0.801 2.45 0.032"/></geometry>
    </collision>
    <!-- body: the drawer fronts (x = -2.68) to the back panel -->
    <visual>
      <origin xyz="0.01 -0.005 0.46" rpy="0 0 0"/>
      <geometry><box size="0.58 2.26 0.72"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.01 -0.005 0.46" rpy="0 0 0"/>
      <geometry><box size="0.58 2.26 0.72"/></geometry>
    </collision>
    <!-- skirting, set back 5 cm -->
    <visual>
      <origin xyz="0.0245 -0.005 0.05" rpy="0 0 0"/>
      <geometry><box size="0.511 2.2 0.1"/></geometry>
      <material name="white"/>
    </visual>
    <collision>
      <origin xyz="0.0245 -0.005 0.05" rpy="0 0 0"/>
      <geometry><box size="0.511 2.2 0.1"/></geometry>
    </collision>
    <!-- the stove -->
    <visual>
      <origin xyz="-0.001 -0.77 0.8535" rpy="0 0 0"/>
      <geometry><box size="0.5 0.57 0.003"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-0.001 -0.77 0.8535" rpy="0 0 0"/>
      <geometry><box size="0.5 0.57 0.003"/></geometry>
    </collision>
    <!-- handles, bottom row -->
    <visual>
      <origin xyz="-0.333 -0.005 0.3375" rpy="0 0 0"/>
      <geometry><box size="0.016 2.11 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-0.333 -0.005 0.3375" rpy="0 0 0"/>
      <geometry><box size="0.016 2.11 0.015"/></geometry>
    </collision>
    <!-- handles, middle row -->
    <visual>
      <origin xyz="-0.333 -0.005 0.6275" rpy="0 0 0"/>
      <geometry><box size="0.016 2.11 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-0.333 -0.005 0.6275" rpy="0 0 0"/>
      <geometry><box size="0.016 2.11 0.015"/></geometry>
    </collision>
    <!-- handles, top row -->
    <visual>
      <origin xyz="-0.333 -0.005 0.7675" rpy="0 0 0"/>
      <geometry><box size="0.016 2.11 0.015"/></geometry>
      <material name="steel"/>
    </visual>
    <collision>
      <origin xyz="-0.333 -0.005 0.7675" rpy="0 0 0"/>
      <geometry><box size="0.016 2.11 0.015"/></geometry>
    </collision>
  </link>
</robot>
