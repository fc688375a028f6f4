<?xml version="1.0"?>
<!--
  armar.urdf: a bimanual upper body in the manner of ARMAR-III for supportbench.

  Frames and units: SI (m, kg, rad, N, N m). base_link is the robot's root and is
  welded to the world; supportbench places it at X_WB (default: 0.6 m behind the
  table centre, x = -0.6, 0.1 m behind the table edge, on the table-top plane z = 0,
  facing +x). At the zero
  configuration the torso is upright, both arms hang straight down along -z and
  both palms face forward (+x).

  Chain per arm (7 DoF): shoulder pitch (y), shoulder roll (x), shoulder yaw (z,
  along the upper arm), elbow (y), wrist yaw (z, along the forearm), wrist pitch
  (y), wrist roll (x). Hip: yaw (z) then pitch (y, positive leans forward).
  Shoulder joints sit 0.43 m above base_link, 0.22 m to either side; upper arm
  0.30 m, forearm 0.30 m (elbow to wrist centre), wrist centre to palm centre 0.115 m.

  ft_left / ft_right: force-torque sensor frames, welded 0.03 m below the wrist
  centre; axes parallel to the forearm link frames (z towards the elbow, x
  the palm normal). Everything below the sensor (the hand) is what it weighs.

  palm_left / palm_right: origin at the centre of the palm's surface; +z is the
  outward palm normal, +x points along the fingers, +y = z cross x.
  A palm facing down (to press or push from above) has z_P = -z_W; a palm
  facing up (to catch a falling object) has z_P = +z_W.

  Collision shapes (boxes, cylinders along the link z axis, spheres; URDF has no capsule):
  pedestal box 0.2 x 0.3 x 0.78 (top 1 cm below the table-top plane; 0.3 m wide so the hands
  hanging at q = 0, 0.175 m from the midline, clear it by 2.5 cm), hip cylinder r 0.095,
  torso: a chest box 0.18 x 0.32 x 0.1 under the shoulders (1 cm from the shoulder spheres,
  2 cm from the upper arms at q = 0) on a waist box 0.18 x 0.18 x 0.28 (narrower than the
  visual, so that a hanging arm can swing in front of the body, as the IK solutions of
  Algorithm 1 do with shoulder roll up to 0.25 rad inwards); per arm a shoulder sphere r 0.05 at the shoulder centre, the upper arm cylinder
  r 0.04 from 2 cm below the shoulder centre to the elbow plus an elbow sphere r 0.04, the
  forearm cylinder r 0.04 (0.12 m) and wrist cylinder r 0.035 (0.16 m, ending 2 cm short of
  the wrist centre), the sensor box 4.2 x 7.6 x 1.5 cm (3 mm short of the palm plane) with a sphere r 0.015
  at the wrist centre (on the sensor link: the pitch and roll axes pass through it) and the hand box.
  Shapes of links joined by one joint overlap at that joint; no other pair touches at q = 0
  or at the ready pose (robot/README.md).
-->
<robot name="armar">
  <!-- Fixed pedestal standing for the lower body and platform; its top is the table-top plane. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 -0.4" rpy="0 0 0"/>
      <mass value="30"/>
      <inertia ixx="2" ixy="0" ixz="0" iyy="1.7" iyz="0" izz="0.5"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.4" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.8"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.4" rpy="0 0 0"/>
      <geometry><box size="0.2 0.3 0.78"/></geometry>
    </collision>
  </link>
  <joint name="hip_yaw" type="revolute">
    <parent link="base_link"/>
    <child link="hip_link"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="200" velocity="1"/>
  </joint>
  <link name="hip_link">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00541667" ixy="0" ixz="0" iyy="0.00541667" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.05"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><cylinder radius="0.095" length="0.04"/></geometry>
    </collision>
  </link>
  <!-- Positive hip pitch leans the torso forward, towards the table. -->
  <joint name="hip_pitch" type="revolute">
    <parent link="hip_link"/>
    <child link="torso_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="1" effort="300" velocity="1"/>
  </joint>
  <link name="torso_link">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="0.3445" ixy="0" ixz="0" iyy="0.25" iyz="0" izz="0.1945"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.2 0.34 0.4"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.35" rpy="0 0 0"/>
      <geometry><box size="0.18 0.32 0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.16" rpy="0 0 0"/>
      <geometry><box size="0.18 0.18 0.28"/></geometry>
    </collision>
  </link>
  <!-- Left arm: negative shoulder pitch raises the arm forwards. -->
  <joint name="left_shoulder_pitch" type="revolute">
    <parent link="torso_link"/>
    <child link="left_shoulder_link1"/>
    <origin xyz="0 0.22 0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="80" velocity="1.5"/>
  </joint>
  <link name="left_shoulder_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000533333" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="left_shoulder_roll" type="revolute">
    <parent link="left_shoulder_link1"/>
    <child link="left_shoulder_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.6" upper="2" effort="80" velocity="1.5"/>
  </joint>
  <link name="left_shoulder_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000533333" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="left_shoulder_yaw" type="revolute">
    <parent link="left_shoulder_link2"/>
    <child link="left_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="60" velocity="1.5"/>
  </joint>
  <link name="left_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0160125" ixy="0" ixz="0" iyy="0.0160125" iyz="0" izz="0.002025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.3" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <!-- Negative elbow flexes the forearm forwards/upwards. -->
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper_arm"/>
    <child link="left_forearm"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="0" effort="60" velocity="1.5"/>
  </joint>
  <link name="left_forearm">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00128" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="left_wrist_yaw" type="revolute">
    <parent link="left_forearm"/>
    <child link="left_wrist_link1"/>
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="20" velocity="2"/>
  </joint>
  <link name="left_wrist_link1">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002405" ixy="0" ixz="0" iyy="0.002405" iyz="0" izz="0.00049"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.18"/></geometry>
    </visual>
    <!-- Slimmer than the visual wrist for the same reason: 2 cm, 0.5 cm past the palm plane. -->
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="left_wrist_pitch" type="revolute">
    <parent link="left_wrist_link1"/>
    <child link="left_wrist_link2"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="20" velocity="2"/>
  </joint>
  <link name="left_wrist_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.66667e-05" ixy="0" ixz="0" iyy="2.66667e-05" iyz="0" izz="2.66667e-05"/>
    </inertial>
  </link>
  <joint name="left_wrist_roll" type="revolute">
    <parent link="left_wrist_link2"/>
    <child link="left_wrist_link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="20" velocity="2"/>
  </joint>
  <link name="left_wrist_link3">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.08333e-05" ixy="0" ixz="0" iyy="2.08333e-05" iyz="0" izz="2.66667e-05"/>
    </inertial>
  </link>
  <!-- Left wrist force-torque sensor frame. -->
  <joint name="left_ft_joint" type="fixed">
    <parent link="left_wrist_link3"/>
    <child link="ft_left"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="ft_left">
    <inertial>
      <origin xyz="0 0 -0.0075" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.375e-05" ixy="0" ixz="0" iyy="8.375e-05" iyz="0" izz="0.00016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.015"/></geometry>
    </visual>
    <!-- In collision the sensor stops 3 mm short of the palm plane (it may stand out behind
         the hand) and the wrist centre is no thicker than the flat hand (the visual puck is
         4 cm in radius): a palm laid flat on a box top would otherwise rest on the sensor's
         rim, 2.3 cm past the palm plane. -->
    <collision>
      <origin xyz="-0.009 0 -0.0075" rpy="0 0 0"/>
      <geometry><box size="0.042 0.076 0.015"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>
  <!-- Everything from here on hangs from the sensor. -->
  <joint name="left_hand_joint" type="fixed">
    <parent link="ft_left"/>
    <child link="left_hand"/>
    <origin xyz="0 0 -0.015" rpy="0 0 0"/>
  </joint>
  <!-- Flat hand: a 0.03 x 0.09 x 0.14 m box; the palm is its +x face. -->
  <link name="left_hand">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001385" ixy="0" ixz="0" iyy="0.001025" iyz="0" izz="0.00045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.03 0.09 0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.03 0.09 0.14"/></geometry>
    </collision>
  </link>
  <!-- Palm frame: z = outward palm normal (hand +x), x = along the fingers (hand -z). -->
  <joint name="left_palm_joint" type="fixed">
    <parent link="left_hand"/>
    <child link="palm_left"/>
    <origin xyz="0.015 0 -0.07" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="palm_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.66667e-07" ixy="0" ixz="0" iyy="1.66667e-07" iyz="0" izz="1.66667e-07"/>
    </inertial>
  </link>
  <!-- Right arm: negative shoulder pitch raises the arm forwards. -->
  <joint name="right_shoulder_pitch" type="revolute">
    <parent link="torso_link"/>
    <child link="right_shoulder_link1"/>
    <origin xyz="0 -0.22 0.36" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3" upper="1" effort="80" velocity="1.5"/>
  </joint>
  <link name="right_shoulder_link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000533333" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="right_shoulder_roll" type="revolute">
    <parent link="right_shoulder_link1"/>
    <child link="right_shoulder_link2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="0.6" effort="80" velocity="1.5"/>
  </joint>
  <link name="right_shoulder_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000533333" ixy="0" ixz="0" iyy="0.000533333" iyz="0" izz="0.000533333"/>
    </inertial>
  </link>
  <joint name="right_shoulder_yaw" type="revolute">
    <parent link="right_shoulder_link2"/>
    <child link="right_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="60" velocity="1.5"/>
  </joint>
  <link name="right_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.0160125" ixy="0" ixz="0" iyy="0.0160125" iyz="0" izz="0.002025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.3"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.16" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.28"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.3" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <!-- Negative elbow flexes the forearm forwards/upwards. -->
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper_arm"/>
    <child link="right_forearm"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.4" upper="0" effort="60" velocity="1.5"/>
  </joint>
  <link name="right_forearm">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.00128" ixy="0" ixz="0" iyy="0.00128" iyz="0" izz="0.00064"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.12"/></geometry>
    </collision>
  </link>
  <joint name="right_wrist_yaw" type="revolute">
    <parent link="right_forearm"/>
    <child link="right_wrist_link1"/>
    <origin xyz="0 0 -0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="20" velocity="2"/>
  </joint>
  <link name="right_wrist_link1">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.002405" ixy="0" ixz="0" iyy="0.002405" iyz="0" izz="0.00049"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.18"/></geometry>
    </visual>
    <!-- Slimmer than the visual wrist for the same reason: 2 cm, 0.5 cm past the palm plane. -->
    <collision>
      <origin xyz="0 0 -0.08" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="right_wrist_pitch" type="revolute">
    <parent link="right_wrist_link1"/>
    <child link="right_wrist_link2"/>
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="20" velocity="2"/>
  </joint>
  <link name="right_wrist_link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.66667e-05" ixy="0" ixz="0" iyy="2.66667e-05" iyz="0" izz="2.66667e-05"/>
    </inertial>
  </link>
  <joint name="right_wrist_roll" type="revolute">
    <parent link="right_wrist_link2"/>
    <child link="right_wrist_link3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.8" upper="0.8" effort="20" velocity="2"/>
  </joint>
  <link name="right_wrist_link3">
    <inertial>
      <origin xyz="0 0 -0.015" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="2.08333e-05" ixy="0" ixz="0" iyy="2.08333e-05" iyz="0" izz="2.66667e-05"/>
    </inertial>
  </link>
  <!-- Right wrist force-torque sensor frame. -->
  <joint name="right_ft_joint" type="fixed">
    <parent link="right_wrist_link3"/>
    <child link="ft_right"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="ft_right">
    <inertial>
      <origin xyz="0 0 -0.0075" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="8.375e-05" ixy="0" ixz="0" iyy="8.375e-05" iyz="0" izz="0.00016"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.015"/></geometry>
    </visual>
    <!-- In collision the sensor stops 3 mm short of the palm plane (it may stand out behind
         the hand) and the wrist centre is no thicker than the flat hand (the visual puck is
         4 cm in radius): a palm laid flat on a box top would otherwise rest on the sensor's
         rim, 2.3 cm past the palm plane. -->
    <collision>
      <origin xyz="-0.009 0 -0.0075" rpy="0 0 0"/>
      <geometry><box size="0.042 0.076 0.015"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>
  <!-- Everything from here on hangs from the sensor. -->
  <joint name="right_hand_joint" type="fixed">
    <parent link="ft_right"/>
    <child link="right_hand"/>
    <origin xyz="0 0 -0.015" rpy="0 0 0"/>
  </joint>
  <!-- Flat hand: a 0.03 x 0.09 x 0.14 m box; the palm is its +x face. -->
  <link name="right_hand">
    <inertial>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001385" ixy="0" ixz="0" iyy="0.001025" iyz="0" izz="0.00045"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.03 0.09 0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.07" rpy="0 0 0"/>
      <geometry><box size="0.03 0.09 0.14"/></geometry>
    </collision>
  </link>
  <!-- Palm frame: z = outward palm normal (hand +x), x = along the fingers (hand -z). -->
  <joint name="right_palm_joint" type="fixed">
    <parent link="right_hand"/>
    <child link="palm_right"/>
    <origin xyz="0.015 0 -0.07" rpy="0 1.5707963267948966 0"/>
  </joint>
  <link name="palm_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1.66667e-07" ixy="0" ixz="0" iyy="1.66667e-07" iyz="0" izz="1.66667e-07"/>
    </inertial>
  </link>
</robot>
