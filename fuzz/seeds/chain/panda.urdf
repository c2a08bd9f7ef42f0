<?xml version="1.0"?>
<!-- The Franka Emika Panda's kinematic tree as franka_description publishes it
     (joint origins and axes only; no inertias, meshes or limits): seven
     revolute joints, the flange 0.107 past joint 7, the hand turned by -45°
     about the flange's z, and the tool centre point 0.1034 further out. -->
<robot name="panda">
  <link name="panda_link0"/><link name="panda_link1"/><link name="panda_link2"/>
  <link name="panda_link3"/><link name="panda_link4"/><link name="panda_link5"/>
  <link name="panda_link6"/><link name="panda_link7"/><link name="panda_link8"/>
  <link name="panda_hand"/><link name="panda_hand_tcp"/>
  <joint name="panda_joint1" type="revolute">
    <origin rpy="0 0 0" xyz="0 0 0.333"/><parent link="panda_link0"/><child link="panda_link1"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="panda_joint2" type="revolute">
    <origin rpy="-1.5707963267948966 0 0" xyz="0 0 0"/><parent link="panda_link1"/><child link="panda_link2"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="panda_joint3" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0 -0.316 0"/><parent link="panda_link2"/><child link="panda_link3"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="panda_joint4" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0.0825 0 0"/><parent link="panda_link3"/><child link="panda_link4"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="panda_joint5" type="revolute">
    <origin rpy="-1.5707963267948966 0 0" xyz="-0.0825 0.384 0"/><parent link="panda_link4"/><child link="panda_link5"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="panda_joint6" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0 0 0"/><parent link="panda_link5"/><child link="panda_link6"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="panda_joint7" type="revolute">
    <origin rpy="1.5707963267948966 0 0" xyz="0.088 0 0"/><parent link="panda_link6"/><child link="panda_link7"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="panda_joint8" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.107"/><parent link="panda_link7"/><child link="panda_link8"/>
  </joint>
  <joint name="panda_hand_joint" type="fixed">
    <parent link="panda_link8"/><child link="panda_hand"/><origin rpy="0 0 -0.7853981633974483" xyz="0 0 0"/>
  </joint>
  <joint name="panda_hand_tcp_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.1034"/><parent link="panda_hand"/><child link="panda_hand_tcp"/>
  </joint>
</robot>
