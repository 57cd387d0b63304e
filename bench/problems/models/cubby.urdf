<?xml version="1.0"?>
<!-- A cubby: a shelf box open at the front only (its -y side). Inside 0.60 m wide (x), 0.36 m deep (y) and
     0.60 m tall, its floor's upper face at z = 0.80 m, boards 2 cm thick; it stands on a 4 x 4 cm post.
     Origin on the floor under the centre of the inside; z up. The UR5 family bench/families.py ur5_shelf
     puts objects in a row from the front to the back of it. (Its size: a 0.4 x 0.45 m inside took the
     UR5 several times the iterations to take one carton out, its forearm squeezed between the walls.) -->
<robot name="cubby">
  <material name="pine"><color rgba="0.8 0.65 0.45 1"/></material>
  <link name="cubby">
    <inertial>
      <origin xyz="0 0 0.9" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="1.5" ixy="0" ixz="0" iyy="1.5" iyz="0" izz="0.5"/>
    </inertial>
    <!-- floor: x -0.32 .. 0.32, y -0.20 .. 0.20, upper face at z = 0.80 -->
    <visual><origin xyz="0 0 0.79"/><geometry><box size="0.64 0.40 0.02"/></geometry><material name="pine"/></visual>
    <collision><origin xyz="0 0 0.79"/><geometry><box size="0.64 0.40 0.02"/></geometry></collision>
    <!-- top: the same board, its lower face at z = 1.40 -->
    <visual><origin xyz="0 0 1.41"/><geometry><box size="0.64 0.40 0.02"/></geometry><material name="pine"/></visual>
    <collision><origin xyz="0 0 1.41"/><geometry><box size="0.64 0.40 0.02"/></geometry></collision>
    <!-- sides: inner faces at x = -0.30 and 0.30, from the floor to the top -->
    <visual><origin xyz="-0.31 0 1.10"/><geometry><box size="0.02 0.40 0.60"/></geometry><material name="pine"/></visual>
    <collision><origin xyz="-0.31 0 1.10"/><geometry><box size="0.02 0.40 0.60"/></geometry></collision>
    <visual><origin xyz="0.31 0 1.10"/><geometry><box size="0.02 0.40 0.60"/></geometry><material name="pine"/></visual>
    <collision><origin xyz="0.31 0 1.10"/><geometry><box size="0.02 0.40 0.60"/></geometry></collision>
    <!-- back: inner face at y = 0.18 -->
    <visual><origin xyz="0 0.19 1.10"/><geometry><box size="0.60 0.02 0.60"/></geometry><material name="pine"/></visual>
    <collision><origin xyz="0 0.19 1.10"/><geometry><box size="0.60 0.02 0.60"/></geometry></collision>
    <!-- post: 0.04 x 0.04, from the floor to the underside of the cubby's floor -->
    <visual><origin xyz="0 0 0.39"/><geometry><box size="0.04 0.04 0.78"/></geometry><material name="pine"/></visual>
    <collision><origin xyz="0 0 0.39"/><geometry><box size="0.04 0.04 0.78"/></geometry></collision>
  </link>
</robot>
