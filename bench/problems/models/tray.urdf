<?xml version="1.0"?>
<!-- A tray: a 0.16 x 0.16 x 0.01 floor (upper face at z = 0.01) and 1 cm rims 3 cm tall. Origin under the floor's centre. -->
<robot name="tray">
  <link name="tray">
    <inertial><origin xyz="0 0 0.01"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <visual><origin xyz="0 0 0.005"/><geometry><box size="0.16 0.16 0.01"/></geometry></visual>
    <collision><origin xyz="0 0 0.005"/><geometry><box size="0.16 0.16 0.01"/></geometry></collision>
    <visual><origin xyz="0.075 0 0.015"/><geometry><box size="0.01 0.16 0.03"/></geometry></visual>
    <collision><origin xyz="0.075 0 0.015"/><geometry><box size="0.01 0.16 0.03"/></geometry></collision>
    <visual><origin xyz="-0.075 0 0.015"/><geometry><box size="0.01 0.16 0.03"/></geometry></visual>
    <collision><origin xyz="-0.075 0 0.015"/><geometry><box size="0.01 0.16 0.03"/></geometry></collision>
    <visual><origin xyz="0 0.075 0.015"/><geometry><box size="0.14 0.01 0.03"/></geometry></visual>
    <collision><origin xyz="0 0.075 0.015"/><geometry><box size="0.14 0.01 0.03"/></geometry></collision>
    <visual><origin xyz="0 -0.075 0.015"/><geometry><box size="0.14 0.01 0.03"/></geometry></visual>
    <collision><origin xyz="0 -0.075 0.015"/><geometry><box size="0.14 0.01 0.03"/></geometry></collision>
  </link>
</robot>
