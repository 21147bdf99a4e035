<?xml version="1.0"?>
<!--
  CloPeMa dual-arm testbed (Czech Technical University in Prague): a pedestal with a rotating
  torso (ext_axis) carrying two Yaskawa Motoman MA1400 six-axis arms; 13 revolute joints.

  Plain URDF (no xacro), SI units (metres, radians, rad/s). Every revolute axis is the local z.

  Sources (see ../shared/docs/ROBOT-DATA.md of the fold-plan project):
    * CloPeMa ROS description, clopema_testbed/clopema_description
      (public repository gerac83/ug_bluerobot, robots/clopema_CVUT.urdf.xacro):
      kinematic tree, joint origins, limits, velocity limits, tool frames.
    * CloPeMa kinematics code: MA1400 standard DH table
      (alpha, a, theta offset, d in mm: (-pi/2,150,0,450) (pi,614,3pi/2,0) (-pi/2,200,0,0)
       (pi/2,0,0,-640) (pi/2,30,3pi/2,0) (0,0,0,200)); tests/robot_fk_dh.rs checks that these
      origins reproduce it.
    * Independent MA1400 CAD model (kleinma/ma1400_sim): link extents behind the conservative
      collision boxes below.
  Conventions: at ext_axis = 0 the robot faces base_link -y; r1 is the right arm.
  Frames per arm: tip_link (flange face), gripper, ee (tool centre point at the finger tip).
  Allowed collision pairs beyond adjacent links: clopema.allowed.toml beside this file.
-->
<robot name="clopema">
  <link name="base_link"/>
  <link name="r750_base">
    <visual name="pedestal">
      <origin xyz="0 0 0.255" rpy="0 0 0"/>
      <geometry><box size="1.09 0.74 0.51"/></geometry>
    </visual>
    <collision name="pedestal">
      <origin xyz="0 0 0.255" rpy="0 0 0"/>
      <geometry><box size="1.09 0.74 0.51"/></geometry>
    </collision>
  </link>
  <link name="r750">
    <visual name="torso_plate">
      <origin xyz="-0.0875 0 0.0995" rpy="0 0 0"/>
      <geometry><box size="0.775 0.85 0.217"/></geometry>
    </visual>
    <collision name="torso_plate">
      <origin xyz="-0.0875 0 0.0995" rpy="0 0 0"/>
      <geometry><box size="0.775 0.85 0.217"/></geometry>
    </collision>
    <visual name="mast">
      <origin xyz="-0.45 0 0.92" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 1.6"/></geometry>
    </visual>
    <collision name="mast">
      <origin xyz="-0.45 0 0.92" rpy="0 0 0"/>
      <geometry><box size="0.2 0.2 1.6"/></geometry>
    </collision>
  </link>
  <joint name="r750_base_joint" type="fixed">
    <parent link="base_link"/>
    <child link="r750_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="ext_axis" type="revolute">
    <parent link="r750_base"/>
    <child link="r750"/>
    <origin xyz="0 0 0.51" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0071" upper="2.0071" velocity="2.845" effort="1000"/>
  </joint>
  <link name="r1_link_1">
    <visual>
      <origin xyz="-0.045 -0.0015 0.089" rpy="0 0 0"/>
      <geometry><box size="0.396 0.303 0.1785"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.045 -0.0015 0.089" rpy="0 0 0"/>
      <geometry><box size="0.396 0.303 0.1785"/></geometry>
    </collision>
  </link>
  <link name="r1_link_2">
    <visual>
      <origin xyz="0.015 0 0.3785" rpy="0 0 0"/>
      <geometry><box size="0.47 0.4 0.4"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.015 0 0.3785" rpy="0 0 0"/>
      <geometry><box size="0.47 0.4 0.4"/></geometry>
    </collision>
  </link>
  <link name="r1_link_3">
    <visual>
      <origin xyz="0 -0.3 -0.125" rpy="1.5707963267948966 0 0"/>
      <geometry><box size="0.175 0.175 0.8"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.3 -0.125" rpy="1.5707963267948966 0 0"/>
      <geometry><box size="0.175 0.175 0.8"/></geometry>
    </collision>
  </link>
  <link name="r1_link_4">
    <visual>
      <origin xyz="0.115 -0.005 0.0225" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
      <geometry><box size="0.35 0.36 0.39"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.115 -0.005 0.0225" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
      <geometry><box size="0.35 0.36 0.39"/></geometry>
    </collision>
  </link>
  <link name="r1_link_5">
    <visual>
      <origin xyz="-0.01 0.006 -0.415" rpy="0 0 0"/>
      <geometry><box size="0.17 0.176 0.6"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.01 0.006 -0.415" rpy="0 0 0"/>
      <geometry><box size="0.17 0.176 0.6"/></geometry>
    </collision>
  </link>
  <link name="r1_link_6">
    <visual>
      <origin xyz="-0.0745 -0.0185 -0.009" rpy="0 0 0"/>
      <geometry><box size="0.247 0.123 0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.0745 -0.0185 -0.009" rpy="0 0 0"/>
      <geometry><box size="0.247 0.123 0.12"/></geometry>
    </collision>
  </link>
  <link name="r1_link_7"/>
  <link name="r1_tip_link"/>
  <link name="r1_gripper">
    <visual>
      <origin xyz="0 0 0.153" rpy="0 0 0"/>
      <geometry><box size="0.09 0.112 0.306"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.153" rpy="0 0 0"/>
      <geometry><box size="0.09 0.112 0.306"/></geometry>
    </collision>
  </link>
  <link name="r1_ee"/>
  <link name="r2_link_1">
    <visual>
      <origin xyz="-0.045 -0.0015 0.089" rpy="0 0 0"/>
      <geometry><box size="0.396 0.303 0.1785"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.045 -0.0015 0.089" rpy="0 0 0"/>
      <geometry><box size="0.396 0.303 0.1785"/></geometry>
    </collision>
  </link>
  <link name="r2_link_2">
    <visual>
      <origin xyz="0.015 0 0.3785" rpy="0 0 0"/>
      <geometry><box size="0.47 0.4 0.4"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.015 0 0.3785" rpy="0 0 0"/>
      <geometry><box size="0.47 0.4 0.4"/></geometry>
    </collision>
  </link>
  <link name="r2_link_3">
    <visual>
      <origin xyz="0 -0.3 -0.125" rpy="1.5707963267948966 0 0"/>
      <geometry><box size="0.175 0.175 0.8"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.3 -0.125" rpy="1.5707963267948966 0 0"/>
      <geometry><box size="0.175 0.175 0.8"/></geometry>
    </collision>
  </link>
  <link name="r2_link_4">
    <visual>
      <origin xyz="0.115 -0.005 0.0225" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
      <geometry><box size="0.35 0.36 0.39"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.115 -0.005 0.0225" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
      <geometry><box size="0.35 0.36 0.39"/></geometry>
    </collision>
  </link>
  <link name="r2_link_5">
    <visual>
      <origin xyz="-0.01 0.006 -0.415" rpy="0 0 0"/>
      <geometry><box size="0.17 0.176 0.6"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.01 0.006 -0.415" rpy="0 0 0"/>
      <geometry><box size="0.17 0.176 0.6"/></geometry>
    </collision>
  </link>
  <link name="r2_link_6">
    <visual>
      <origin xyz="-0.0745 -0.0185 -0.009" rpy="0 0 0"/>
      <geometry><box size="0.247 0.123 0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.0745 -0.0185 -0.009" rpy="0 0 0"/>
      <geometry><box size="0.247 0.123 0.12"/></geometry>
    </collision>
  </link>
  <link name="r2_link_7"/>
  <link name="r2_tip_link"/>
  <link name="r2_gripper">
    <visual>
      <origin xyz="0 0 0.153" rpy="0 0 0"/>
      <geometry><box size="0.09 0.112 0.306"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.153" rpy="0 0 0"/>
      <geometry><box size="0.09 0.112 0.306"/></geometry>
    </collision>
  </link>
  <link name="r2_ee"/>
  <joint name="r1_joint_f1" type="fixed">
    <parent link="r750"/>
    <child link="r1_link_1"/>
    <origin xyz="0 -0.25 0.16" rpy="0.261799 0 0"/>
  </joint>
  <joint name="r2_joint_f1" type="fixed">
    <parent link="r750"/>
    <child link="r2_link_1"/>
    <origin xyz="0 0.25 0.16" rpy="-0.261799 0 0"/>
  </joint>
  <joint name="r1_joint_s" type="revolute">
    <parent link="r1_link_1"/>
    <child link="r1_link_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="3.84" effort="1000"/>
  </joint>
  <joint name="r1_joint_l" type="revolute">
    <parent link="r1_link_2"/>
    <child link="r1_link_3"/>
    <origin xyz="0.15 0 0.45" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.7053" velocity="3.491" effort="1000"/>
  </joint>
  <joint name="r1_joint_u" type="revolute">
    <parent link="r1_link_3"/>
    <child link="r1_link_4"/>
    <origin xyz="0 -0.614 0" rpy="3.141592653589793 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3963" upper="1.6057" velocity="3.84" effort="1000"/>
  </joint>
  <joint name="r1_joint_r" type="revolute">
    <parent link="r1_link_4"/>
    <child link="r1_link_5"/>
    <origin xyz="0.2 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" velocity="7.156" effort="1000"/>
  </joint>
  <joint name="r1_joint_b" type="revolute">
    <parent link="r1_link_5"/>
    <child link="r1_link_6"/>
    <origin xyz="0 0 -0.64" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7854" upper="3.1416" velocity="7.156" effort="1000"/>
  </joint>
  <joint name="r1_joint_t" type="revolute">
    <parent link="r1_link_6"/>
    <child link="r1_link_7"/>
    <origin xyz="0 -0.03 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.4732" upper="3.4732" velocity="10.647" effort="1000"/>
  </joint>
  <joint name="r1_joint_tip" type="fixed">
    <parent link="r1_link_7"/>
    <child link="r1_tip_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="r1_joint_gripper" type="fixed">
    <parent link="r1_tip_link"/>
    <child link="r1_gripper"/>
    <origin xyz="0 0 0.04775" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="r1_joint_ee" type="fixed">
    <parent link="r1_gripper"/>
    <child link="r1_ee"/>
    <origin xyz="0.0025 0 0.295" rpy="0 0 0"/>
  </joint>
  <joint name="r2_joint_s" type="revolute">
    <parent link="r2_link_1"/>
    <child link="r2_link_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9671" upper="2.9671" velocity="3.84" effort="1000"/>
  </joint>
  <joint name="r2_joint_l" type="revolute">
    <parent link="r2_link_2"/>
    <child link="r2_link_3"/>
    <origin xyz="0.15 0 0.45" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.7053" velocity="3.491" effort="1000"/>
  </joint>
  <joint name="r2_joint_u" type="revolute">
    <parent link="r2_link_3"/>
    <child link="r2_link_4"/>
    <origin xyz="0 -0.614 0" rpy="3.141592653589793 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3963" upper="1.6057" velocity="3.84" effort="1000"/>
  </joint>
  <joint name="r2_joint_r" type="revolute">
    <parent link="r2_link_4"/>
    <child link="r2_link_5"/>
    <origin xyz="0.2 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" velocity="7.156" effort="1000"/>
  </joint>
  <joint name="r2_joint_b" type="revolute">
    <parent link="r2_link_5"/>
    <child link="r2_link_6"/>
    <origin xyz="0 0 -0.64" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.7854" upper="3.1416" velocity="7.156" effort="1000"/>
  </joint>
  <joint name="r2_joint_t" type="revolute">
    <parent link="r2_link_6"/>
    <child link="r2_link_7"/>
    <origin xyz="0 -0.03 0" rpy="1.5707963267948966 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.4732" upper="3.4732" velocity="10.647" effort="1000"/>
  </joint>
  <joint name="r2_joint_tip" type="fixed">
    <parent link="r2_link_7"/>
    <child link="r2_tip_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
  <joint name="r2_joint_gripper" type="fixed">
    <parent link="r2_tip_link"/>
    <child link="r2_gripper"/>
    <origin xyz="0 0 0.04775" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="r2_joint_ee" type="fixed">
    <parent link="r2_gripper"/>
    <child link="r2_ee"/>
    <origin xyz="0.0025 0 0.295" rpy="0 0 0"/>
  </joint>
</robot>
