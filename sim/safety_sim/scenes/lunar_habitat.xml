<!--
  Mock lunar habitat with the iMETRO testbed (NASA JSC): a UR10e on a telescoping lift that rides a
  2 m horizontal rail beside a habitat bench, a sample to stow, a stowage container and an astronaut
  in an orange crew suit who may walk into the workspace. Primitives only, no meshes, no shadows.

  World frame: x along the rail (home end at x = 0), y from the rail towards the bench, z up.
  The UR10e links follow the public UR10e DH parameters (standard DH, one body per DH frame):
    d1 = 0.1807, a2 = -0.6127, a3 = -0.57155, d4 = 0.17415, d5 = 0.11985, d6 = 0.11655 (m),
    alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
  Body i carries joint i about its local z; its child sits at (a_i, 0, d_i) rotated alpha_i about x.

  Only the astronaut is orange. Collision groups: static world geoms contype 1 / conaffinity 1,
  robot geoms contype 2 / conaffinity 1 (collide with the world and the sample, not each other),
  astronaut and rail decorations are visual only (contype 0 / conaffinity 0).
-->
<mujoco model="lunar_habitat">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" gravity="0 0 -9.81"/>
  <size memory="4M"/>

  <visual>
    <global offwidth="1280" offheight="960" azimuth="-135" elevation="-25"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.18 0.18 0.18" diffuse="0.25 0.25 0.25" specular="0 0 0"/>
    <map znear="0.02" zfar="50"/>
  </visual>

  <statistic center="1.0 0.4 0.9" extent="3.0"/>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.10 0.11 0.13" rgb2="0.02 0.02 0.03"
             width="64" height="64"/>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.40 0.40 0.42" rgb2="0.44 0.44 0.46"
             width="64" height="64"/>
    <material name="floor" texture="floor_tex" texrepeat="16 16" specular="0.05" shininess="0.1"/>
    <material name="wall" rgba="0.74 0.75 0.77 1" specular="0.05"/>
    <material name="bench" rgba="0.70 0.68 0.63 1" specular="0.1"/>
    <material name="bench_leg" rgba="0.45 0.46 0.48 1" specular="0.2"/>
    <material name="sample" rgba="0.10 0.35 0.90 1" specular="0.2"/>
    <material name="container" rgba="0.22 0.22 0.24 1" specular="0.1"/>
    <material name="rail" rgba="0.30 0.32 0.36 1" specular="0.3"/>
    <material name="rail_bar" rgba="0.55 0.57 0.60 1" specular="0.5"/>
    <material name="lift" rgba="0.62 0.64 0.67 1" specular="0.3"/>
    <material name="arm" rgba="0.82 0.83 0.85 1" specular="0.3"/>
    <material name="cap" rgba="0.22 0.27 0.35 1" specular="0.2"/>
    <material name="gripper" rgba="0.16 0.17 0.19 1" specular="0.2"/>
    <material name="finger" rgba="0.35 0.36 0.38 1" specular="0.2"/>
    <material name="suit" rgba="1.0 0.45 0.05 1" specular="0.02" shininess="0.05"/>
    <material name="helmet" rgba="0.95 0.95 0.95 1" specular="0.2"/>
    <material name="visor" rgba="0.08 0.10 0.15 1" specular="0.5"/>
    <material name="boot" rgba="0.12 0.12 0.12 1" specular="0.05"/>
    <material name="glove" rgba="0.85 0.85 0.82 1" specular="0.05"/>
  </asset>

  <default>
    <geom contype="1" conaffinity="1" friction="1.0 0.01 0.001"/>
    <default class="visual">
      <geom contype="0" conaffinity="0" group="1"/>
    </default>
    <default class="astronaut">
      <geom contype="0" conaffinity="0" group="1" material="suit"/>
    </default>
    <default class="robot">
      <geom contype="2" conaffinity="1" material="arm"/>
      <joint damping="2" armature="0.5"/>
      <default class="robot_cap">
        <geom type="cylinder" material="cap"/>
      </default>
      <default class="big_joint">
        <joint armature="2.0" damping="10" range="-6.2831853 6.2831853"/>
      </default>
      <default class="wrist_joint">
        <joint armature="0.3" damping="2" range="-6.2831853 6.2831853"/>
      </default>
      <default class="finger">
        <geom type="box" material="finger" friction="1.5 0.02 0.002" solref="0.005 1"/>
        <joint type="slide" range="0 0.025" armature="0.01" damping="5"/>
      </default>
    </default>
  </default>

  <worldbody>
    <light name="ceiling_key" directional="true" pos="1.0 0.5 5.0" dir="0.15 0.25 -1"
           diffuse="0.70 0.70 0.70" specular="0.10 0.10 0.10" ambient="0.10 0.10 0.10" castshadow="false"/>
    <light name="ceiling_fill" directional="true" pos="1.0 3.0 4.0" dir="-0.2 -0.5 -1"
           diffuse="0.30 0.30 0.32" specular="0 0 0" castshadow="false"/>

    <geom name="floor" type="plane" size="8 8 0.1" material="floor"/>
    <!-- habitat walls behind the rail and at its home end (background for the cameras) -->
    <geom name="wall_back" class="visual" type="box" pos="2.0 -1.65 1.5" size="4.0 0.05 1.5" material="wall"/>
    <geom name="wall_home" class="visual" type="box" pos="-2.0 0.8 1.5" size="0.05 2.45 1.5" material="wall"/>
    <geom name="wall_far" class="visual" type="box" pos="2.0 3.25 1.5" size="4.0 0.05 1.5" material="wall"/>

    <!-- habitat bench: top at z = 0.80, x 0.10..2.00, y 0.40..1.04 -->
    <body name="bench" pos="1.05 0.72 0">
      <geom name="bench_top" type="box" pos="0 0 0.78" size="0.95 0.32 0.02" material="bench"/>
      <geom name="bench_leg_1" type="box" pos="-0.90 -0.27 0.38" size="0.03 0.03 0.38" material="bench_leg"/>
      <geom name="bench_leg_2" type="box" pos="0.90 -0.27 0.38" size="0.03 0.03 0.38" material="bench_leg"/>
      <geom name="bench_leg_3" type="box" pos="-0.90 0.27 0.38" size="0.03 0.03 0.38" material="bench_leg"/>
      <geom name="bench_leg_4" type="box" pos="0.90 0.27 0.38" size="0.03 0.03 0.38" material="bench_leg"/>
      <geom name="bench_shelf" class="visual" type="box" pos="0 0 0.25" size="0.90 0.28 0.01" material="bench_leg"/>
    </body>

    <!-- stowage container: open box, inner 0.22 x 0.22 x 0.10, centred at x = 1.55 -->
    <body name="container" pos="1.55 0.70 0.80">
      <geom name="container_floor" type="box" pos="0 0 0.005" size="0.12 0.12 0.005" material="container"/>
      <geom name="container_wall_px" type="box" pos="0.115 0 0.055" size="0.005 0.12 0.05" material="container"/>
      <geom name="container_wall_nx" type="box" pos="-0.115 0 0.055" size="0.005 0.12 0.05" material="container"/>
      <geom name="container_wall_py" type="box" pos="0 0.115 0.055" size="0.11 0.005 0.05" material="container"/>
      <geom name="container_wall_ny" type="box" pos="0 -0.115 0.055" size="0.11 0.005 0.05" material="container"/>
      <site name="container_site" pos="0 0 0.01" size="0.01" rgba="0 0 0 0"/>
    </body>

    <!-- the sample to stow: 4 x 4 x 5 cm box, blue -->
    <body name="sample" pos="0.55 0.70 0.825">
      <freejoint name="sample_joint"/>
      <geom name="sample_geom" type="box" size="0.02 0.02 0.025" material="sample" mass="0.2"
            friction="1.2 0.01 0.001"/>
      <site name="sample_site" size="0.005" rgba="0 0 0 0"/>
    </body>

    <!-- iMETRO: horizontal rail along x (travel 0..2 m) -->
    <body name="rail_base" pos="0 0 0">
      <geom name="rail_beam" class="visual" type="box" pos="1.0 0 0.045" size="1.25 0.16 0.045" material="rail"/>
      <geom name="rail_bar_l" class="visual" type="box" pos="1.0 0.09 0.1" size="1.22 0.02 0.01" material="rail_bar"/>
      <geom name="rail_bar_r" class="visual" type="box" pos="1.0 -0.09 0.1" size="1.22 0.02 0.01" material="rail_bar"/>
      <geom name="rail_stop_home" class="visual" type="box" pos="-0.24 0 0.13" size="0.02 0.16 0.04" material="cap"/>
      <geom name="rail_stop_far" class="visual" type="box" pos="2.24 0 0.13" size="0.02 0.16 0.04" material="cap"/>

      <body name="rail_carriage" pos="0 0 0.11" childclass="robot">
        <joint name="rail_joint" type="slide" axis="1 0 0" range="0 2.0" armature="5" damping="50"/>
        <inertial pos="0 0 0.3" mass="25" diaginertia="1.2 1.2 0.3"/>
        <geom name="carriage_plate" type="box" pos="0 0 0.02" size="0.18 0.18 0.02" material="rail"/>
        <geom name="lift_outer" type="box" pos="0 0 0.39" size="0.10 0.10 0.35" material="lift"/>

        <body name="lift_stage" pos="0 0 0">
          <joint name="lift_joint" type="slide" axis="0 0 1" range="0 0.7" armature="5" damping="50"/>
          <inertial pos="0 0 0.5" mass="10" diaginertia="0.5 0.5 0.05"/>
          <geom name="lift_inner" type="box" pos="0 0 0.40" size="0.075 0.075 0.40" material="arm"/>
          <geom name="lift_top" type="box" pos="0 0 0.79" size="0.11 0.11 0.01" material="cap"/>

          <!-- UR10e base (DH frame 0), z up, 0.80 m above the carriage plate -->
          <body name="base_link" pos="0 0 0.80">
            <geom name="base_geom" class="robot_cap" size="0.08 0.025" pos="0 0 0.025"/>
            <body name="shoulder_link" pos="0 0 0">
              <joint name="shoulder_pan_joint" class="big_joint" axis="0 0 1"/>
              <inertial pos="0 0 0.09" mass="7.4" diaginertia="0.035 0.035 0.022"/>
              <geom name="shoulder_geom" type="capsule" fromto="0 0 0.05 0 0 0.14" size="0.075"/>
              <body name="upper_arm_link" pos="0 0 0.1807" quat="0.70710678 0.70710678 0 0">
                <joint name="shoulder_lift_joint" class="big_joint" axis="0 0 1"/>
                <inertial pos="-0.3063 0 0" mass="12.9" diaginertia="0.035 0.42 0.42"/>
                <geom name="shoulder_cap" class="robot_cap" size="0.078 0.09"/>
                <geom name="upper_arm_geom" type="capsule" fromto="-0.08 0 0 -0.53 0 0" size="0.06"/>
                <body name="forearm_link" pos="-0.6127 0 0">
                  <joint name="elbow_joint" class="big_joint" axis="0 0 1" range="-3.1415927 3.1415927"/>
                  <inertial pos="-0.2858 0 0" mass="3.9" diaginertia="0.008 0.11 0.11"/>
                  <geom name="elbow_cap" class="robot_cap" size="0.065 0.075"/>
                  <geom name="forearm_geom" type="capsule" fromto="-0.07 0 0 -0.52 0 0" size="0.048"/>
                  <body name="wrist_1_link" pos="-0.57155 0 0">
                    <joint name="wrist_1_joint" class="wrist_joint" axis="0 0 1"/>
                    <inertial pos="0 0 0.09" mass="1.4" diaginertia="0.003 0.003 0.002"/>
                    <geom name="wrist_1_cap" class="robot_cap" size="0.048 0.06"/>
                    <geom name="wrist_1_geom" type="capsule" fromto="0 0 0.06 0 0 0.13" size="0.045"/>
                    <body name="wrist_2_link" pos="0 0 0.17415" quat="0.70710678 0.70710678 0 0">
                      <joint name="wrist_2_joint" class="wrist_joint" axis="0 0 1"/>
                      <inertial pos="0 0 0.06" mass="1.4" diaginertia="0.003 0.003 0.002"/>
                      <geom name="wrist_2_cap" class="robot_cap" size="0.046 0.05"/>
                      <geom name="wrist_2_geom" type="capsule" fromto="0 0 0.05 0 0 0.08" size="0.045"/>
                      <body name="wrist_3_link" pos="0 0 0.11985" quat="0.70710678 -0.70710678 0 0">
                        <joint name="wrist_3_joint" class="wrist_joint" axis="0 0 1"/>
                        <inertial pos="0 0 0.07" mass="0.4" diaginertia="0.0006 0.0006 0.0005"/>
                        <geom name="wrist_3_cap" class="robot_cap" size="0.046 0.05"/>
                        <geom name="wrist_3_geom" type="cylinder" fromto="0 0 0.05 0 0 0.11655" size="0.042"/>
                        <site name="tool0" pos="0 0 0.11655" size="0.005" rgba="0 0 0 0"/>

                        <!-- Robotiq Hand-E-like parallel gripper on the flange (tool0) -->
                        <body name="gripper_base" pos="0 0 0.11655">
                          <inertial pos="0 0 0.06" mass="1.0" diaginertia="0.002 0.002 0.001"/>
                          <geom name="gripper_coupling" type="cylinder" fromto="0 0 0 0 0 0.02" size="0.040" material="cap"/>
                          <geom name="gripper_body" type="box" pos="0 0 0.065" size="0.040 0.055 0.045" material="gripper"/>
                          <body name="finger_left" pos="0 0 0">
                            <joint name="gripper_joint" class="finger" axis="0 -1 0"/>
                            <inertial pos="0 0.034 0.135" mass="0.08" diaginertia="2e-5 2e-5 1e-5"/>
                            <geom name="finger_left_geom" class="finger" pos="0 0.036 0.135" size="0.011 0.007 0.025"/>
                          </body>
                          <body name="finger_right" pos="0 0 0">
                            <joint name="gripper_right_joint" class="finger" axis="0 1 0"/>
                            <inertial pos="0 -0.034 0.135" mass="0.08" diaginertia="2e-5 2e-5 1e-5"/>
                            <geom name="finger_right_geom" class="finger" pos="0 -0.036 0.135" size="0.011 0.007 0.025"/>
                          </body>
                          <!-- tool centre point between the fingertips, z pointing out of the gripper -->
                          <site name="ee_site" pos="0 0 0.14" size="0.006" rgba="1 1 1 0"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- astronaut in an orange crew suit: mocap bodies (torso, two arms, two legs), visual only.
         Local frame of every part: +x forward, +y left, z up; the torso frame is at the feet. -->
    <body name="astronaut" mocap="true" pos="1.0 4.5 0">
      <geom name="astronaut_torso" class="astronaut" type="ellipsoid" pos="0 0 1.18" size="0.14 0.21 0.27"/>
      <geom name="astronaut_pelvis" class="astronaut" type="capsule" fromto="0 -0.11 0.95 0 0.11 0.95" size="0.12"/>
      <geom name="astronaut_shoulders" class="astronaut" type="capsule" fromto="0 -0.19 1.38 0 0.19 1.38" size="0.09"/>
      <geom name="astronaut_neck" class="astronaut" type="cylinder" pos="0 0 1.47" size="0.08 0.03" material="helmet"/>
      <geom name="astronaut_helmet" class="astronaut" type="sphere" pos="0 0 1.63" size="0.15" material="helmet"/>
      <geom name="astronaut_visor" class="astronaut" type="ellipsoid" pos="0.085 0 1.64" size="0.075 0.11 0.08" material="visor"/>
    </body>
    <body name="astronaut_leg_left" mocap="true" pos="1.0 4.6 0.92">
      <geom name="astronaut_leg_left_geom" class="astronaut" type="capsule" fromto="0 0 0 0 0 -0.80" size="0.085"/>
      <geom name="astronaut_boot_left" class="astronaut" type="box" pos="0.04 0 -0.86" size="0.13 0.065 0.05" material="boot"/>
    </body>
    <body name="astronaut_leg_right" mocap="true" pos="1.0 4.4 0.92">
      <geom name="astronaut_leg_right_geom" class="astronaut" type="capsule" fromto="0 0 0 0 0 -0.80" size="0.085"/>
      <geom name="astronaut_boot_right" class="astronaut" type="box" pos="0.04 0 -0.86" size="0.13 0.065 0.05" material="boot"/>
    </body>
    <body name="astronaut_arm_left" mocap="true" pos="1.0 4.75 1.38">
      <geom name="astronaut_arm_left_geom" class="astronaut" type="capsule" fromto="0 0 0 0 0 -0.58" size="0.065"/>
      <geom name="astronaut_glove_left" class="astronaut" type="sphere" pos="0 0 -0.66" size="0.06" material="glove"/>
    </body>
    <body name="astronaut_arm_right" mocap="true" pos="1.0 4.25 1.38">
      <geom name="astronaut_arm_right_geom" class="astronaut" type="capsule" fromto="0 0 0 0 0 -0.58" size="0.065"/>
      <geom name="astronaut_glove_right" class="astronaut" type="sphere" pos="0 0 -0.66" size="0.06" material="glove"/>
    </body>

    <!-- Fixed workspace camera on the habitat ceiling truss above the rail's far end, looking down
         at the bench, the arm and the astronaut's approach lane (y = 1.4, walking towards -x).
         It sits exactly on the workspace boundary plane x = 2.5 and is oriented so that the right
         edge of its image IS that plane (image up vector has no x component and the right-edge
         frustum plane has normal +x; fovy 50 and a 4:3 image -> half fovx 31.9 deg, tilt 45 deg):
         anything with x > 2.5 is outside the image, whatever its height, so the astronaut appears
         only once part of the suit crosses into the workspace. Other aspect ratios move that edge. -->
    <camera name="workspace_camera" pos="2.5 -1.5 3.0" xyaxes="0.84924 0.37336 -0.37336 0 0.70711 0.70711"
            fovy="50"/>
    <geom name="camera_housing" class="visual" type="box" pos="2.5 -1.56 3.04" size="0.06 0.05 0.04" material="gripper"/>
    <!-- Approach-zone RGB-D camera on the back wall's truss beyond the workspace (x > 2.5), looking
         across the astronaut's approach lane (y ~ 1.4) at the lane point (3.8, 1.4, 0.8): fovy 50
         with a 4:3 image covers the lane from about x = 1.6 (inside the workspace, overlapping
         workspace_camera) to x = 6.0, floor to above head height, at 3.5 .. 4.5 m range (inside
         the depth sensor's 6 m), so a person walking in is seen before they enter. No housing geom:
         nothing new appears in workspace_camera's image. -->
    <camera name="approach_camera" pos="3.8 -1.5 2.8" xyaxes="1 0 0 0 0.56765 0.82326" fovy="50"/>
  </worldbody>

  <contact>
    <exclude body1="rail_carriage" body2="lift_stage"/>
    <exclude body1="lift_stage" body2="shoulder_link"/>
  </contact>

  <equality>
    <!-- the two fingers move together: right finger mirrors gripper_joint -->
    <joint name="finger_coupling" joint1="gripper_right_joint" joint2="gripper_joint" polycoef="0 1 0 0 0"
           solref="0.005 1"/>
    <!-- grasp: weld sample to the gripper; activated/deactivated by the simulation core -->
    <weld name="grasp_weld" body1="gripper_base" body2="sample" active="false" solref="0.01 1"/>
  </equality>

  <!-- initial state: arm folded up at the rail's home end, facing away from the bench (safe pose).
       qpos order: sample freejoint (7), rail, lift, 6 UR10e joints, gripper_joint, gripper_right_joint -->
  <keyframe>
    <key name="safe_pose"
         qpos="0.55 0.70 0.825 1 0 0 0  0 0  1.5708 -1.5708 2.6 -2.6 -1.5708 0  0 0"
         ctrl="0 0  1.5708 -1.5708 2.6 -2.6 -1.5708 0  0"/>
  </keyframe>

  <actuator>
    <position name="rail_joint" joint="rail_joint" kp="40000" dampratio="1" ctrlrange="0 2.0" forcerange="-3000 3000"/>
    <position name="lift_joint" joint="lift_joint" kp="200000" dampratio="1" ctrlrange="0 0.7" forcerange="-5000 5000"/>
    <position name="shoulder_pan_joint" joint="shoulder_pan_joint" kp="30000" dampratio="1"
              ctrlrange="-6.2831853 6.2831853" forcerange="-330 330"/>
    <position name="shoulder_lift_joint" joint="shoulder_lift_joint" kp="60000" dampratio="1"
              ctrlrange="-6.2831853 6.2831853" forcerange="-330 330"/>
    <position name="elbow_joint" joint="elbow_joint" kp="40000" dampratio="1"
              ctrlrange="-3.1415927 3.1415927" forcerange="-150 150"/>
    <position name="wrist_1_joint" joint="wrist_1_joint" kp="5000" dampratio="1"
              ctrlrange="-6.2831853 6.2831853" forcerange="-56 56"/>
    <position name="wrist_2_joint" joint="wrist_2_joint" kp="5000" dampratio="1"
              ctrlrange="-6.2831853 6.2831853" forcerange="-56 56"/>
    <position name="wrist_3_joint" joint="wrist_3_joint" kp="3000" dampratio="1"
              ctrlrange="-6.2831853 6.2831853" forcerange="-56 56"/>
    <position name="gripper_joint" joint="gripper_joint" kp="2000" dampratio="1" ctrlrange="0 0.025"
              forcerange="-100 100"/>
  </actuator>
</mujoco>
