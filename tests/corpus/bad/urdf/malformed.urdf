<?xml version="1.0"?>
<!-- Two legs of a hip and a knee each, sphere feet; the base's mesh resolves nowhere. -->
<robot name="stick">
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
    <inertial><mass value="0.3"/><origin xyz="0 0 -0.1"/><inertia ixx="0.001" iyy="0.001" izz="0.0001" ixy="0" ix