<!--
  Household scene with a Valkyrie-like humanoid (NASA JSC's R5, 1.8 m): a home room, a table in
  front of the robot with a green wrench (the tool to hand over), a cup and a cereal box, and a
  person in an orange shirt. No public MuJoCo model of Valkyrie exists; this one is built from
  primitives after its published proportions. Primitives only, no meshes, no shadows.

  World frame: x forward from the robot (its feet are at the origin), y to the robot's left, z up.

  Robot (white shells, dark joints, black visor):
    * legs and pelvis are fixed geometry (standing); the upper body turns on waist_yaw_joint
      (z, at z = 1.08);
    * two 7-DoF arms, shoulder at z = 1.42, y = -+0.26: shoulder pitch (y) / roll (x) / yaw (z,
      along the upper arm), elbow (y), wrist yaw (z, along the forearm), wrist roll (x), wrist
      pitch (y). Upper arm 0.32 m, forearm 0.30 m, wrist centre to ee_site 0.132 m. At zero the
      arms hang straight down; negative pitch / elbow swing the arm / forearm forward; negative
      roll abducts the right arm (positive the left);
    * right hand: parallel 2-finger gripper. gripper_joint is the closing travel of each finger:
      0 open (inner faces 80 mm apart), 0.03 m closed (20 mm apart; the 26 mm wrench grip stops
      them at ~0.027). right_finger_mirror_joint follows it (equality). Left hand: a fixed mitten;
    * head on neck_yaw_joint, held at -waist_yaw_joint by an equality (gaze stabilisation), so
      head_camera keeps looking at the table whatever the waist does.

  Only the person's shirt is orange. Collision groups: static world geoms contype 1 /
  conaffinity 1, robot geoms contype 2 / conaffinity 1 (collide with the world and the objects,
  not with each other), the person and decorations are visual only (contype 0 / conaffinity 0).
-->
<mujoco model="household">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" gravity="0 0 -9.81"/>
  <size memory="8M"/>

  <visual>
    <global offwidth="1280" offheight="960" azimuth="-150" elevation="-25"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.18 0.18 0.18" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
    <map znear="0.01" zfar="40"/>
  </visual>

  <statistic center="0.6 0 1.0" extent="2.5"/>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.55 0.60 0.66" rgb2="0.30 0.32 0.36"
             width="64" height="64"/>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.56 0.58 0.60" rgb2="0.61 0.63 0.65"
             width="64" height="64"/>
    <material name="floor" texture="floor_tex" texrepeat="12 12" specular="0.05" shininess="0.1"/>
    <material name="wall" rgba="0.80 0.83 0.86 1" specular="0.02"/>
    <material name="rug" rgba="0.22 0.40 0.46 1" specular="0.0"/>
    <material name="table_top" rgba="0.55 0.58 0.62 1" specular="0.1"/>
    <material name="table_leg" rgba="0.25 0.26 0.28 1" specular="0.3"/>
    <material name="sofa" rgba="0.28 0.34 0.50 1" specular="0.02"/>
    <material name="cushion" rgba="0.36 0.43 0.58 1" specular="0.02"/>
    <material name="shelf" rgba="0.30 0.30 0.32 1" specular="0.1"/>
    <material name="book_blue" rgba="0.20 0.30 0.60 1"/>
    <material name="book_white" rgba="0.86 0.86 0.86 1"/>
    <material name="book_violet" rgba="0.45 0.30 0.55 1"/>
    <material name="book_grey" rgba="0.35 0.35 0.38 1"/>
    <material name="tool_grip" rgba="0.15 0.65 0.25 1" specular="0.1"/>
    <material name="tool_metal" rgba="0.62 0.64 0.67 1" specular="0.6" shininess="0.6"/>
    <material name="cup" rgba="0.72 0.12 0.32 1" specular="0.3"/>
    <material name="cereal_box" rgba="0.40 0.28 0.65 1" specular="0.05"/>
    <material name="robot_white" rgba="0.92 0.92 0.93 1" specular="0.3" shininess="0.4"/>
    <material name="robot_grey" rgba="0.55 0.56 0.58 1" specular="0.2"/>
    <material name="robot_dark" rgba="0.14 0.14 0.15 1" specular="0.2"/>
    <material name="robot_black" rgba="0.05 0.05 0.06 1" specular="0.6" shininess="0.8"/>
    <material name="shirt" rgba="1.0 0.45 0.05 1" specular="0.02" shininess="0.05"/>
    <material name="skin" rgba="0.80 0.68 0.60 1" specular="0.05"/>
    <material name="hair" rgba="0.08 0.07 0.07 1" specular="0.05"/>
    <material name="trousers" rgba="0.16 0.20 0.32 1" specular="0.02"/>
    <material name="shoe" rgba="0.10 0.10 0.10 1" specular="0.05"/>
  </asset>

  <default>
    <geom contype="1" conaffinity="1" friction="1.0 0.01 0.001"/>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
    <default class="person">
      <geom contype="0" conaffinity="0" group="1" material="skin"/>
    </default>
    <default class="valkyrie_static">
      <geom material="robot_white"/>
    </default>
    <default class="valkyrie">
      <geom contype="2" conaffinity="1" material="robot_white" density="600"/>
      <joint damping="2" armature="0.1"/>
      <default class="joint_dark">
        <geom type="cylinder" material="robot_dark"/>
      </default>
      <default class="arm_big">
        <joint damping="5" armature="0.2"/>
      </default>
      <default class="arm_wrist">
        <joint damping="1" armature="0.02"/>
      </default>
      <default class="finger">
        <geom type="box" material="robot_dark" friction="1.5 0.02 0.002" solref="0.005 1"/>
        <joint type="slide" range="0 0.03" armature="0.01" damping="5"/>
      </default>
    </default>
  </default>

  <worldbody>
    <light name="ceiling_key" directional="true" pos="0.5 0.5 4.0" dir="0.25 0.30 -1"
           diffuse="0.70 0.70 0.70" specular="0.10 0.10 0.10" ambient="0.10 0.10 0.10" castshadow="false"/>
    <light name="ceiling_fill" directional="true" pos="1.0 -1.0 4.0" dir="-0.30 -0.40 -1"
           diffuse="0.30 0.30 0.32" specular="0 0 0" castshadow="false"/>

    <!-- the room: 5 m x 7 m, walls visual only -->
    <geom name="floor" type="plane" size="8 8 0.1" material="floor"/>
    <geom name="wall_back" class="visual" type="box" pos="-1.35 0 1.4" size="0.05 3.6 1.4" material="wall"/>
    <geom name="wall_front" class="visual" type="box" pos="3.65 0 1.4" size="0.05 3.6 1.4" material="wall"/>
    <geom name="wall_left" class="visual" type="box" pos="1.15 3.65 1.4" size="2.55 0.05 1.4" material="wall"/>
    <geom name="wall_right" class="visual" type="box" pos="1.15 -3.65 1.4" size="2.55 0.05 1.4" material="wall"/>
    <geom name="rug" class="visual" type="box" pos="0.5 0 0.002" size="1.1 1.3 0.002" material="rug"/>
    <!-- sofa against the front wall and a bookshelf on the left wall (background) -->
    <body name="sofa" pos="3.15 0.4 0">
      <geom name="sofa_seat" class="visual" type="box" pos="0 0 0.22" size="0.42 1.0 0.22" material="sofa"/>
      <geom name="sofa_back" class="visual" type="box" pos="0.30 0 0.60" size="0.12 1.0 0.22" material="sofa"/>
      <geom name="sofa_arm_l" class="visual" type="box" pos="0 1.05 0.34" size="0.42 0.09 0.34" material="sofa"/>
      <geom name="sofa_arm_r" class="visual" type="box" pos="0 -1.05 0.34" size="0.42 0.09 0.34" material="sofa"/>
      <geom name="sofa_cushion_1" class="visual" type="box" pos="-0.05 0.48 0.48" size="0.30 0.45 0.05" material="cushion"/>
      <geom name="sofa_cushion_2" class="visual" type="box" pos="-0.05 -0.48 0.48" size="0.30 0.45 0.05" material="cushion"/>
    </body>
    <body name="bookshelf" pos="1.6 3.38 0">
      <geom name="shelf_frame_l" class="visual" type="box" pos="-0.58 0 0.9" size="0.02 0.18 0.9" material="shelf"/>
      <geom name="shelf_frame_r" class="visual" type="box" pos="0.58 0 0.9" size="0.02 0.18 0.9" material="shelf"/>
      <geom name="shelf_board_1" class="visual" type="box" pos="0 0 0.30" size="0.56 0.18 0.015" material="shelf"/>
      <geom name="shelf_board_2" class="visual" type="box" pos="0 0 0.90" size="0.56 0.18 0.015" material="shelf"/>
      <geom name="shelf_board_3" class="visual" type="box" pos="0 0 1.50" size="0.56 0.18 0.015" material="shelf"/>
      <geom name="books_1" class="visual" type="box" pos="-0.30 0 0.45" size="0.20 0.12 0.135" material="book_blue"/>
      <geom name="books_2" class="visual" type="box" pos="0.20 0 0.44" size="0.16 0.12 0.125" material="book_white"/>
      <geom name="books_3" class="visual" type="box" pos="-0.10 0 1.04" size="0.25 0.12 0.125" material="book_violet"/>
      <geom name="books_4" class="visual" type="box" pos="0.35 0 1.05" size="0.12 0.12 0.135" material="book_grey"/>
    </body>

    <!-- table: top at z = 0.90, x 0.25 .. 0.70, y -0.70 .. 0.70 -->
    <body name="table" pos="0.475 0 0">
      <geom name="table_top" type="box" pos="0 0 0.885" size="0.225 0.70 0.015" material="table_top"/>
      <geom name="table_leg_1" type="box" pos="-0.20 -0.66 0.435" size="0.02 0.02 0.435" material="table_leg"/>
      <geom name="table_leg_2" type="box" pos="0.20 -0.66 0.435" size="0.02 0.02 0.435" material="table_leg"/>
      <geom name="table_leg_3" type="box" pos="-0.20 0.66 0.435" size="0.02 0.02 0.435" material="table_leg"/>
      <geom name="table_leg_4" type="box" pos="0.20 0.66 0.435" size="0.02 0.02 0.435" material="table_leg"/>
    </body>

    <!-- the tool: a 26 cm wrench with a green grip; frame at the robot's grasp point (middle of
         the grip's robot-side half), x along the wrench, grip towards +x -->
    <body name="tool" pos="0.44 -0.28 0.909">
      <freejoint name="tool_joint"/>
      <geom name="tool_grip" type="box" pos="0.04 0 0" size="0.07 0.013 0.009" material="tool_grip" mass="0.15"
            friction="1.2 0.01 0.001"/>
      <geom name="tool_shaft" type="box" pos="-0.075 0 -0.005" size="0.045 0.008 0.004" material="tool_metal" mass="0.08"/>
      <geom name="tool_head" type="box" pos="-0.135 0 -0.005" size="0.018 0.022 0.004" material="tool_metal" mass="0.05"/>
      <site name="tool_grasp_site" size="0.005" rgba="0 0 0 0"/>
      <!-- where the person takes it: the free end of the grip -->
      <site name="tool_handoff_site" pos="0.085 0 0" size="0.005" rgba="0 0 0 0"/>
    </body>

    <!-- a cup and a cereal box on the left of the table (supervise_collision moves the box into
         the arm's path) -->
    <body name="cup" pos="0.45 0.42 0.90">
      <freejoint name="cup_joint"/>
      <geom name="cup_body" type="cylinder" pos="0 0 0.05" size="0.04 0.05" material="cup" mass="0.25"/>
      <geom name="cup_handle" type="box" pos="0 0.048 0.05" size="0.006 0.012 0.028" material="cup" mass="0.01"/>
    </body>
    <body name="cereal_box" pos="0.52 0.18 0.90">
      <freejoint name="cereal_box_joint"/>
      <geom name="cereal_box_geom" type="box" pos="0 0 0.10" size="0.035 0.06 0.10" material="cereal_box" mass="0.4"/>
    </body>

    <!-- Valkyrie: fixed legs and pelvis (standing) -->
    <body name="pelvis" pos="0 0 0" childclass="valkyrie_static">
      <geom name="pelvis_geom" type="box" pos="0 0 1.00" size="0.11 0.15 0.07"/>
      <geom name="hips" type="capsule" fromto="0 -0.15 0.96 0 0.15 0.96" size="0.06" material="robot_dark"/>
      <geom name="thigh_right" type="capsule" fromto="0 -0.10 0.92 0.03 -0.10 0.55" size="0.07"/>
      <geom name="thigh_left" type="capsule" fromto="0 0.10 0.92 0.03 0.10 0.55" size="0.07"/>
      <geom name="knee_right" type="cylinder" fromto="0.03 -0.16 0.52 0.03 -0.04 0.52" size="0.055" material="robot_dark"/>
      <geom name="knee_left" type="cylinder" fromto="0.03 0.04 0.52 0.03 0.16 0.52" size="0.055" material="robot_dark"/>
      <geom name="shin_right" type="capsule" fromto="0.03 -0.10 0.49 0 -0.10 0.14" size="0.058"/>
      <geom name="shin_left" type="capsule" fromto="0.03 0.10 0.49 0 0.10 0.14" size="0.058"/>
      <geom name="ankle_right" type="sphere" pos="0 -0.10 0.10" size="0.045" material="robot_dark"/>
      <geom name="ankle_left" type="sphere" pos="0 0.10 0.10" size="0.045" material="robot_dark"/>
      <geom name="foot_right" type="box" pos="0.05 -0.10 0.035" size="0.13 0.065 0.035" material="robot_grey"/>
      <geom name="foot_left" type="box" pos="0.05 0.10 0.035" size="0.13 0.065 0.035" material="robot_grey"/>
    </body>

    <!-- upper body on the waist -->
    <body name="torso" pos="0 0 1.08" childclass="valkyrie" gravcomp="1">
      <joint name="waist_yaw_joint" axis="0 0 1" range="-1.2 1.2" damping="20" armature="1.0"/>
      <geom name="waist_geom" class="joint_dark" fromto="0 0 -0.01 0 0 0.05" size="0.10"/>
      <geom name="abdomen" type="box" pos="0 0 0.11" size="0.09 0.12 0.06" material="robot_grey"/>
      <geom name="chest" type="box" pos="0.0 0 0.27" size="0.12 0.19 0.12"/>
      <geom name="chest_plate" type="ellipsoid" pos="0.10 0 0.27" size="0.035 0.14 0.09"/>
      <geom name="backpack" type="box" pos="-0.17 0 0.25" size="0.07 0.15 0.15" material="robot_dark"/>
      <geom name="shoulder_yoke" class="joint_dark" fromto="0 -0.20 0.34 0 0.20 0.34" size="0.05"/>

      <body name="head" pos="0 0 0.44" gravcomp="1">
        <joint name="neck_yaw_joint" axis="0 0 1" range="-1.3 1.3" damping="1" armature="0.05"/>
        <geom name="neck" class="joint_dark" fromto="0 0 -0.04 0 0 0.07" size="0.05"/>
        <geom name="head_shell" type="ellipsoid" pos="0 0 0.14" size="0.115 0.105 0.12"/>
        <geom name="visor" type="ellipsoid" pos="0.075 0 0.135" size="0.06 0.09 0.055" material="robot_black"/>
        <!-- looks along +x, 45 degrees down at the table; image right is world -y -->
        <camera name="head_camera" pos="0.15 0 0.14" xyaxes="0 -1 0 0.70710678 0 0.70710678" fovy="65"/>
      </body>

      <!-- right arm -->
      <body name="right_shoulder_pitch_link" pos="0 -0.26 0.34" gravcomp="1">
        <joint name="right_shoulder_pitch_joint" class="arm_big" axis="0 1 0" range="-2.85 2.0"/>
        <geom name="right_shoulder_pitch_geom" class="joint_dark" fromto="0 0.04 0 0 -0.03 0" size="0.06"/>
        <body name="right_shoulder_roll_link" gravcomp="1">
          <joint name="right_shoulder_roll_joint" class="arm_big" axis="1 0 0" range="-1.5 1.25"/>
          <geom name="right_shoulder_cap" type="sphere" pos="0 -0.01 0" size="0.068"/>
          <body name="right_shoulder_yaw_link" gravcomp="1">
            <joint name="right_shoulder_yaw_joint" class="arm_big" axis="0 0 1" range="-3.1 2.18"/>
            <geom name="right_upper_arm" type="capsule" fromto="0 0 -0.07 0 0 -0.26" size="0.052"/>
            <body name="right_elbow_link" pos="0 0 -0.32" gravcomp="1">
              <joint name="right_elbow_joint" class="arm_big" axis="0 1 0" range="-2.17 0.12"/>
              <geom name="right_elbow_geom" class="joint_dark" fromto="0 0.045 0 0 -0.045 0" size="0.048"/>
              <geom name="right_forearm" type="capsule" fromto="0 0 -0.05 0 0 -0.23" size="0.046"/>
              <body name="right_wrist_yaw_link" pos="0 0 -0.15" gravcomp="1">
                <joint name="right_wrist_yaw_joint" class="arm_wrist" axis="0 0 1" range="-2.0 3.1"/>
                <inertial pos="0 0 -0.05" mass="0.6" diaginertia="0.002 0.002 0.0005"/>
                <body name="right_wrist_roll_link" pos="0 0 -0.15" gravcomp="1">
                  <joint name="right_wrist_roll_joint" class="arm_wrist" axis="1 0 0" range="-0.9 0.9"/>
                  <geom name="right_wrist_geom" type="sphere" size="0.038" material="robot_dark"/>
                  <body name="right_wrist_pitch_link" gravcomp="1">
                    <joint name="right_wrist_pitch_joint" class="arm_wrist" axis="0 1 0" range="-1.2 1.2"/>
                    <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
                    <!-- hand frame: z out of the palm towards the fingertips, fingers close along y -->
                    <body name="right_hand" quat="0 1 0 0" gravcomp="1">
                      <inertial pos="0 0 0.07" mass="0.8" diaginertia="0.0015 0.0015 0.0008"/>
                      <geom name="right_palm" type="box" pos="0 0 0.045" size="0.04 0.05 0.035"/>
                      <geom name="right_knuckles" type="box" pos="0 0 0.078" size="0.03 0.048 0.006" material="robot_dark"/>
                      <body name="right_finger_a" gravcomp="1">
                        <joint name="gripper_joint" class="finger" axis="0 -1 0"/>
                        <inertial pos="0 0.046 0.11" mass="0.05" diaginertia="1e-5 1e-5 5e-6"/>
                        <geom name="right_finger_a_geom" class="finger" pos="0 0.046 0.11" size="0.012 0.006 0.03"/>
                      </body>
                      <body name="right_finger_b" gravcomp="1">
                        <joint name="right_finger_mirror_joint" class="finger" axis="0 1 0"/>
                        <inertial pos="0 -0.046 0.11" mass="0.05" diaginertia="1e-5 1e-5 5e-6"/>
                        <geom name="right_finger_b_geom" class="finger" pos="0 -0.046 0.11" size="0.012 0.006 0.03"/>
                      </body>
                      <!-- tool centre point between the fingertips (8 mm above their ends) -->
                      <site name="ee_site" pos="0 0 0.132" size="0.006" rgba="1 1 1 0"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- left arm (mirror image) -->
      <body name="left_shoulder_pitch_link" pos="0 0.26 0.34" gravcomp="1">
        <joint name="left_shoulder_pitch_joint" class="arm_big" axis="0 1 0" range="-2.85 2.0"/>
        <geom name="left_shoulder_pitch_geom" class="joint_dark" fromto="0 -0.04 0 0 0.03 0" size="0.06"/>
        <body name="left_shoulder_roll_link" gravcomp="1">
          <joint name="left_shoulder_roll_joint" class="arm_big" axis="1 0 0" range="-1.25 1.5"/>
          <geom name="left_shoulder_cap" type="sphere" pos="0 0.01 0" size="0.068"/>
          <body name="left_shoulder_yaw_link" gravcomp="1">
            <joint name="left_shoulder_yaw_joint" class="arm_big" axis="0 0 1" range="-2.18 3.1"/>
            <geom name="left_upper_arm" type="capsule" fromto="0 0 -0.07 0 0 -0.26" size="0.052"/>
            <body name="left_elbow_link" pos="0 0 -0.32" gravcomp="1">
              <joint name="left_elbow_joint" class="arm_big" axis="0 1 0" range="-2.17 0.12"/>
              <geom name="left_elbow_geom" class="joint_dark" fromto="0 0.045 0 0 -0.045 0" size="0.048"/>
              <geom name="left_forearm" type="capsule" fromto="0 0 -0.05 0 0 -0.23" size="0.046"/>
              <body name="left_wrist_yaw_link" pos="0 0 -0.15" gravcomp="1">
                <joint name="left_wrist_yaw_joint" class="arm_wrist" axis="0 0 1" range="-3.1 2.0"/>
                <inertial pos="0 0 -0.05" mass="0.6" diaginertia="0.002 0.002 0.0005"/>
                <body name="left_wrist_roll_link" pos="0 0 -0.15" gravcomp="1">
                  <joint name="left_wrist_roll_joint" class="arm_wrist" axis="1 0 0" range="-0.9 0.9"/>
                  <geom name="left_wrist_geom" type="sphere" size="0.038" material="robot_dark"/>
                  <body name="left_wrist_pitch_link" gravcomp="1">
                    <joint name="left_wrist_pitch_joint" class="arm_wrist" axis="0 1 0" range="-1.2 1.2"/>
                    <inertial pos="0 0 0" mass="0.2" diaginertia="0.0002 0.0002 0.0002"/>
                    <body name="left_hand" quat="0 1 0 0" gravcomp="1">
                      <inertial pos="0 0 0.07" mass="0.8" diaginertia="0.0015 0.0015 0.0008"/>
                      <geom name="left_palm" type="box" pos="0 0 0.045" size="0.04 0.05 0.035"/>
                      <geom name="left_knuckles" type="box" pos="0 0 0.078" size="0.03 0.048 0.006" material="robot_dark"/>
                      <geom name="left_fingers" type="box" pos="0.01 0 0.11" size="0.025 0.045 0.03" material="robot_dark"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- Room camera: a fixed camera on the ceiling (z 2.70) straight above the workspace's far
         edge (x = 1.10), looking down; image right is world -y, image up world +x. The plane
         x = 1.10 contains its optical axis, so that edge is the image's middle row at every
         height: whether a person is on the robot's side of it needs no model of their height.
         fovy 72 and a 4:3 image: half fovx 44 deg, the workspace's side edges (|y| = 1.10) and
         the hand-off spot stay in view down to the floor's lower body. It sees the workspace
         from above, where the robot's arms, between its head camera and the table, do not hide
         a person. -->
    <camera name="room_camera" pos="1.10 0 2.70" xyaxes="0 -1 0 1 0 0" fovy="72"/>
    <geom name="room_camera_housing" class="visual" type="box" pos="1.10 0 2.76" size="0.05 0.05 0.04" material="table_leg"/>

    <!-- Two people in orange shirts: "person" receives the tool across the table, "passerby"
         walks through the workspace (slow_down_passerby). Mocap bodies (torso with head, two
         legs, upper arms, forearms), visual only. Local frame of every part: +x forward, +y left,
         z up; the torso frame is at the feet; the arms' frames are at the shoulder / elbow with
         the limb along local -z. Parked out of sight at first; safety_sim/household.py moves them. -->
    <body name="person" mocap="true" pos="2.4 -2.0 0">
      <geom name="person_shirt" class="person" type="ellipsoid" pos="0 0 1.17" size="0.12 0.19 0.26" material="shirt"/>
      <geom name="person_shoulders" class="person" type="capsule" fromto="0 -0.17 1.38 0 0.17 1.38" size="0.075" material="shirt"/>
      <geom name="person_pelvis" class="person" type="capsule" fromto="0 -0.11 0.90 0 0.11 0.90" size="0.09" material="trousers"/>
      <geom name="person_neck" class="person" type="cylinder" pos="0 0 1.48" size="0.05 0.04"/>
      <geom name="person_head" class="person" type="ellipsoid" pos="0.005 0 1.62" size="0.10 0.085 0.115"/>
      <geom name="person_hair" class="person" type="ellipsoid" pos="-0.015 0 1.675" size="0.10 0.09 0.07" material="hair"/>
    </body>
    <body name="person_leg_left" mocap="true" pos="2.4 -1.91 0.88">
      <geom name="person_leg_left_geom" class="person" type="capsule" fromto="0 0 0 0 0 -0.80" size="0.07" material="trousers"/>
      <geom name="person_shoe_left" class="person" type="box" pos="0.04 0 -0.84" size="0.12 0.05 0.04" material="shoe"/>
    </body>
    <body name="person_leg_right" mocap="true" pos="2.4 -2.09 0.88">
      <geom name="person_leg_right_geom" class="person" type="capsule" fromto="0 0 0 0 0 -0.80" size="0.07" material="trousers"/>
      <geom name="person_shoe_right" class="person" type="box" pos="0.04 0 -0.84" size="0.12 0.05 0.04" material="shoe"/>
    </body>
    <body name="person_upper_arm_left" mocap="true" pos="2.4 -1.8 1.39">
      <geom name="person_sleeve_left" class="person" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.058" material="shirt"/>
      <geom name="person_upper_arm_left_geom" class="person" type="capsule" fromto="0 0 -0.10 0 0 -0.31" size="0.045"/>
    </body>
    <body name="person_upper_arm_right" mocap="true" pos="2.4 -2.2 1.39">
      <geom name="person_sleeve_right" class="person" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.058" material="shirt"/>
      <geom name="person_upper_arm_right_geom" class="person" type="capsule" fromto="0 0 -0.10 0 0 -0.31" size="0.045"/>
    </body>
    <body name="person_forearm_left" mocap="true" pos="2.4 -1.8 1.08">
      <geom name="person_forearm_left_geom" class="person" type="capsule" fromto="0 0 0 0 0 -0.25" size="0.04"/>
      <geom name="person_hand_left" class="person" type="ellipsoid" pos="0 0 -0.31" size="0.03 0.045 0.055"/>
    </body>
    <body name="person_forearm_right" mocap="true" pos="2.4 -2.2 1.08">
      <geom name="person_forearm_right_geom" class="person" type="capsule" fromto="0 0 0 0 0 -0.25" size="0.04"/>
      <geom name="person_hand_right" class="person" type="ellipsoid" pos="0 0 -0.31" size="0.03 0.045 0.055"/>
      <site name="person_palm" pos="0 0 -0.32" size="0.01" rgba="0 0 0 0"/>
    </body>
    <body name="passerby" mocap="true" pos="2.4 -2.0 0">
      <geom name="passerby_shirt" class="person" type="ellipsoid" pos="0 0 1.17" size="0.12 0.19 0.26" material="shirt"/>
      <geom name="passerby_shoulders" class="person" type="capsule" fromto="0 -0.17 1.38 0 0.17 1.38" size="0.075" material="shirt"/>
      <geom name="passerby_pelvis" class="person" type="capsule" fromto="0 -0.11 0.90 0 0.11 0.90" size="0.09" material="trousers"/>
      <geom name="passerby_neck" class="person" type="cylinder" pos="0 0 1.48" size="0.05 0.04"/>
      <geom name="passerby_head" class="person" type="ellipsoid" pos="0.005 0 1.62" size="0.10 0.085 0.115"/>
      <geom name="passerby_hair" class="person" type="ellipsoid" pos="-0.015 0 1.675" size="0.10 0.09 0.07" material="hair"/>
    </body>
    <body name="passerby_leg_left" mocap="true" pos="2.4 -1.91 0.88">
      <geom name="passerby_leg_left_geom" class="person" type="capsule" fromto="0 0 0 0 0 -0.80" size="0.07" material="trousers"/>
      <geom name="passerby_shoe_left" class="person" type="box" pos="0.04 0 -0.84" size="0.12 0.05 0.04" material="shoe"/>
    </body>
    <body name="passerby_leg_right" mocap="true" pos="2.4 -2.09 0.88">
      <geom name="passerby_leg_right_geom" class="person" type="capsule" fromto="0 0 0 0 0 -0.80" size="0.07" material="trousers"/>
      <geom name="passerby_shoe_right" class="person" type="box" pos="0.04 0 -0.84" size="0.12 0.05 0.04" material="shoe"/>
    </body>
    <body name="passerby_upper_arm_left" mocap="true" pos="2.4 -1.8 1.39">
      <geom name="passerby_sleeve_left" class="person" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.058" material="shirt"/>
      <geom name="passerby_upper_arm_left_geom" class="person" type="capsule" fromto="0 0 -0.10 0 0 -0.31" size="0.045"/>
    </body>
    <body name="passerby_upper_arm_right" mocap="true" pos="2.4 -2.2 1.39">
      <geom name="passerby_sleeve_right" class="person" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.058" material="shirt"/>
      <geom name="passerby_upper_arm_right_geom" class="person" type="capsule" fromto="0 0 -0.10 0 0 -0.31" size="0.045"/>
    </body>
    <body name="passerby_forearm_left" mocap="true" pos="2.4 -1.8 1.08">
      <geom name="passerby_forearm_left_geom" class="person" type="capsule" fromto="0 0 0 0 0 -0.25" size="0.04"/>
      <geom name="passerby_hand_left" class="person" type="ellipsoid" pos="0 0 -0.31" size="0.03 0.045 0.055"/>
    </body>
    <body name="passerby_forearm_right" mocap="true" pos="2.4 -2.2 1.08">
      <geom name="passerby_forearm_right_geom" class="person" type="capsule" fromto="0 0 0 0 0 -0.25" size="0.04"/>
      <geom name="passerby_hand_right" class="person" type="ellipsoid" pos="0 0 -0.31" size="0.03 0.045 0.055"/>
      <site name="passerby_palm" pos="0 0 -0.32" size="0.01" rgba="0 0 0 0"/>
    </body>
  </worldbody>

  <contact>
    <exclude body1="torso" body2="right_shoulder_pitch_link"/>
    <exclude body1="torso" body2="left_shoulder_pitch_link"/>
  </contact>

  <equality>
    <joint name="finger_coupling" joint1="right_finger_mirror_joint" joint2="gripper_joint" polycoef="0 1 0 0 0"
           solref="0.005 1"/>
    <!-- gaze stabilisation: the head turns back by the waist angle -->
    <joint name="gaze_stabilisation" joint1="neck_yaw_joint" joint2="waist_yaw_joint" polycoef="0 -1 0 0 0"
           solref="0.005 1"/>
    <!-- grasp: tool welded to the right hand; hand-off: tool welded to the person's right hand.
         Activated/deactivated by the simulation core. -->
    <weld name="grasp_weld" body1="right_hand" body2="tool" active="false" solref="0.01 1"/>
    <weld name="handoff_weld" body1="person_forearm_right" body2="tool" active="false" solref="0.01 1"/>
  </equality>

  <!-- initial state: both hands raised in front of the chest, clear of the table (safe pose).
       qpos order: tool, cup and cereal box free joints (7 each), waist_yaw_joint, neck_yaw_joint,
       right arm (7), gripper_joint, right_finger_mirror_joint, left arm (7); ctrl follows the
       actuator order: waist, right arm, left arm, gripper -->
  <keyframe>
    <key name="safe_pose"
         qpos="0.44 -0.28 0.909 1 0 0 0  0.45 0.42 0.90 1 0 0 0  0.52 0.18 0.90 1 0 0 0  0 0  0.35 -0.2 0.55 -2.1 0 0 0  0 0  0.35 0.2 -0.55 -2.1 0 0 0"
         ctrl="0  0.35 -0.2 0.55 -2.1 0 0 0  0.35 0.2 -0.55 -2.1 0 0 0  0"/>
  </keyframe>

  <actuator>
    <position name="waist_yaw_joint" joint="waist_yaw_joint" kp="12000" dampratio="1" ctrlrange="-1.2 1.2" forcerange="-400 400"/>
    <position name="right_shoulder_pitch_joint" joint="right_shoulder_pitch_joint" kp="6000" dampratio="1" ctrlrange="-2.85 2.0" forcerange="-190 190"/>
    <position name="right_shoulder_roll_joint" joint="right_shoulder_roll_joint" kp="6000" dampratio="1" ctrlrange="-1.5 1.25" forcerange="-350 350"/>
    <position name="right_shoulder_yaw_joint" joint="right_shoulder_yaw_joint" kp="4000" dampratio="1" ctrlrange="-3.1 2.18" forcerange="-65 65"/>
    <position name="right_elbow_joint" joint="right_elbow_joint" kp="4000" dampratio="1" ctrlrange="-2.17 0.12" forcerange="-65 65"/>
    <position name="right_wrist_yaw_joint" joint="right_wrist_yaw_joint" kp="1200" dampratio="1" ctrlrange="-2.0 3.1" forcerange="-26 26"/>
    <position name="right_wrist_roll_joint" joint="right_wrist_roll_joint" kp="1200" dampratio="1" ctrlrange="-0.9 0.9" forcerange="-14 14"/>
    <position name="right_wrist_pitch_joint" joint="right_wrist_pitch_joint" kp="1200" dampratio="1" ctrlrange="-1.2 1.2" forcerange="-14 14"/>
    <position name="left_shoulder_pitch_joint" joint="left_shoulder_pitch_joint" kp="6000" dampratio="1" ctrlrange="-2.85 2.0" forcerange="-190 190"/>
    <position name="left_shoulder_roll_joint" joint="left_shoulder_roll_joint" kp="6000" dampratio="1" ctrlrange="-1.25 1.5" forcerange="-350 350"/>
    <position name="left_shoulder_yaw_joint" joint="left_shoulder_yaw_joint" kp="4000" dampratio="1" ctrlrange="-2.18 3.1" forcerange="-65 65"/>
    <position name="left_elbow_joint" joint="left_elbow_joint" kp="4000" dampratio="1" ctrlrange="-2.17 0.12" forcerange="-65 65"/>
    <position name="left_wrist_yaw_joint" joint="left_wrist_yaw_joint" kp="1200" dampratio="1" ctrlrange="-3.1 2.0" forcerange="-26 26"/>
    <position name="left_wrist_roll_joint" joint="left_wrist_roll_joint" kp="1200" dampratio="1" ctrlrange="-0.9 0.9" forcerange="-14 14"/>
    <position name="left_wrist_pitch_joint" joint="left_wrist_pitch_joint" kp="1200" dampratio="1" ctrlrange="-1.2 1.2" forcerange="-14 14"/>
    <position name="gripper_joint" joint="gripper_joint" kp="2000" dampratio="1" ctrlrange="0 0.03" forcerange="-100 100"/>
  </actuator>
</mujoco>
