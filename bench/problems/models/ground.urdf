<?xml version="1.0"?>
<!-- The ground plane of HPP's ur3-spheres benchmark (hpp-python tests/benchmarks/ur3-spheres.py), with the
     dimensions of hpp-environments' construction_set/ground.urdf: a 2 x 1 m slab whose top face is z = 0
     (the balls rest on it). Its collision box there sits 1 cm lower (z from -0.03 to -0.01); here it is the
     visual's, top face at z = 0, since a contact polygon must lie on its link's collision geometry (the
     compiler refuses one off it: what rests on it would rest in mid-air). -->
<robot name="ground">
  <link name="ground">
    <visual>
      <origin xyz="0 0 -0.01"/>
      <geometry><box size="2 1 0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01"/>
      <geometry><box size="2 1 0.02"/></geometry>
    </collision>
  </link>
</robot>
