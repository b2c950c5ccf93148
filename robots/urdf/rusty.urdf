<?xml version="1.0"?>
<!-- Rusty: locbench's default differential-drive robot.
     A round base (radius 0.18 m) on two wheels (radius 0.04 m, 0.28 m apart) with a rear
     caster and a 2-D LiDAR 0.15 m above the axle, mounted through a two-level fixed chain.
     Frames follow REP-103/REP-105: base_link at axle height, base_footprint on the ground.
     Inertias are those of solid cylinders/spheres: izz = m r^2 / 2, ixx = m (3 r^2 + h^2) / 12. -->
<robot name="rusty">
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.18" length="0.10"/>
      </geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.18" length="0.10"/>
      </geometry>
    </visual>
    <!-- Battery behind the axle: the centre of mass sits 3 cm back so the caster carries load. -->
    <inertial>
      <origin xyz="-0.03 0 0.07" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.03573" ixy="0" ixz="0" iyy="0.03573" iyz="0" izz="0.0648"/>
    </inertial>
  </link>

  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_footprint"/>
    <origin xyz="0 0 -0.04" rpy="0 0 0"/>
  </joint>

  <link name="wheel_left_link">
    <collision>
      <geometry>
        <cylinder radius="0.04" length="0.025"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0000904" ixy="0" ixz="0" iyy="0.0000904" iyz="0" izz="0.00016"/>
    </inertial>
  </link>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.14 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="wheel_right_link">
    <collision>
      <geometry>
        <cylinder radius="0.04" length="0.025"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0000904" ixy="0" ixz="0" iyy="0.0000904" iyz="0" izz="0.00016"/>
    </inertial>
  </link>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.14 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>

  <link name="caster_link">
    <collision>
      <geometry>
        <sphere radius="0.015"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="0.05"/>
      <inertia ixx="0.0000045" ixy="0" ixz="0" iyy="0.0000045" iyz="0" izz="0.0000045"/>
    </inertial>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="-0.13 0 -0.025" rpy="0 0 0"/>
  </joint>

  <link name="laser_mount_link"/>
  <joint name="laser_mount_joint" type="fixed">
    <parent link="base_link"/>
    <child link="laser_mount_link"/>
    <origin xyz="0.06 0 0.12" rpy="0 0 0"/>
  </joint>

  <link name="laser">
    <collision>
      <geometry>
        <cylinder radius="0.035" length="0.04"/>
      </geometry>
    </collision>
    <inertial>
      <mass value="0.17"/>
      <inertia ixx="0.00007473" ixy="0" ixz="0" iyy="0.00007473" iyz="0" izz="0.00010413"/>
    </inertial>
  </link>
  <joint name="laser_joint" type="fixed">
    <parent link="laser_mount_link"/>
    <child link="laser"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>
</robot>
