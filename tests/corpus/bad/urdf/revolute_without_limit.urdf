<?xml version="1.0"?>
<!-- L_knee is revolute without a limit element: urdfdom refuses it. -->
<robot name="revolute_without_limit">
  <link name="base">
    <inertial><mass value="4.0"/><inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="package://no_such_package/meshes/base.stl"/></geometry></visual>
  </link>
  <link name="L_thigh">
    <inertial><mass value="0.5"/><origin xyz="0 0 -0.1"/><inertia ixx="0.002" iyy="0.002" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="L_hip" type="revolute">
    <parent link="base"/><child link="L_thigh"/>
    <origin xyz="0 0.1 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.2" upper="3.2" effort="20" velocity="10"/>
  </joint>
  <link name="L_shin">
    <inertial><mass value="0.3"/><origin xyz="0 0 -0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="L_knee" type="revolute">
    <parent link="L_thigh"/><child link="L_shin"/>
    <origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/>
    
  </joint>
  <link name="L_foot">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="L_ankle" type="fixed">
    <parent link="L_shin"/><child link="L_foot"/>
    <origin xyz="0 0 -0.2"/>
  </joint>
  <link name="R_thigh">
    <inertial><mass value="0.5"/><origin xyz="0 0 -0.1"/><inertia ixx="0.002" iyy="0.002" izz="0.0002" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="R_hip" type="revolute">
    <parent link="base"/><child link="R_thigh"/>
    <origin xyz="0 -0.1 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.2" upper="3.2" effort="20" velocity="10"/>
  </joint>
  <link name="R_shin">
    <inertial><mass value="0.3"/><origin xyz="0 0 -0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.0001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="R_knee" type="revolute">
    <parent link="R_thigh"/><child link="R_shin"/>
    <origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="-0.1" effort="20" velocity="10"/>
  </joint>
  <link name="R_foot">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" iyy="1e-5" izz="1e-5" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <joint name="R_ankle" type="fixed">
    <parent link="R_shin"/><child link="R_foot"/>
    <origin xyz="0 0 -0.2"/>
  </joint>
</robot>
