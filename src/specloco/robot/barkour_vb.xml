<!--
  specloco's Barkour vB model, written for MJX from the published numbers of Google's Barkour vB
  (MuJoCo Menagerie, Apache-2.0): kinematic tree, link masses, inertias and offsets, joint axes and
  ranges, armature, foot spheres and contact parameters are those numbers. Geometry is primitive
  (no meshes): only the four foot spheres collide, and only with the floor, as in the reference model.

  Differences from the reference, all deliberate:
    * actuators and damping follow the paper's joystick env: position servos kp = 35
      (gainprm 35, biasprm [0, -35, 0]) and joint damping 0.5239 N m s/rad playing the kd role;
    * timestep 0.004 s (the env's sim_dt; 5 substeps per 0.02 s control step);
    * the imu_frame site is aligned with the torso frame (the reference rotates it 180 deg about z),
      so gyro / local_linvel / accelerometer read directly in the body frame (x forward, z up);
    * a floor, a light, a tracking camera and the `home` keyframe are part of this file.

  Joint and actuator order: abduction, hip, knee for front_left, hind_left, front_right, hind_right.
-->
<mujoco model="specloco_barkour_vb">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.004" iterations="1" ls_iterations="5">
    <flag eulerdamp="disable"/>
  </option>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="120" elevation="-20" offwidth="1280" offheight="720"/>
  </visual>

  <default>
    <default class="bk">
      <!-- visual primitives: never collide, no mass (every body has an explicit <inertial>) -->
      <geom contype="0" conaffinity="0" group="2" density="0"/>
      <site group="5"/>
      <joint damping="0.5239" armature="0.011" frictionloss="0"/>
      <general forcerange="-18 18" biastype="affine" gainprm="35 0 0" biasprm="0 -35 0"/>
      <default class="bk/abduction">
        <joint range="-1.0472 1.0472"/>
        <general ctrlrange="-0.9472 0.9472"/>
        <geom rgba="0.980392 0.713726 0.00392157 1"/>
      </default>
      <default class="bk/hip">
        <joint range="-1.54706 3.02902"/>
        <general ctrlrange="-1.44706 2.92902"/>
      </default>
      <default class="bk/knee">
        <joint range="0 2.44346"/>
        <general ctrlrange="0.1 2.34346"/>
      </default>
      <default class="bk/upper_left">
        <geom rgba="0.972549 0.529412 0.00392157 1"/>
      </default>
      <default class="bk/upper_right">
        <geom rgba="0.513726 0.737255 0.407843 1"/>
      </default>
      <default class="bk/lower">
        <geom type="capsule" size="0.013" fromto="0 0 0 -0.21425 -0.0779806 0" rgba="0.615686 0.811765 0.929412 1"/>
      </default>
      <default class="bk/torso">
        <geom rgba="0.8 0.74902 0.913725 1"/>
      </default>
      <default class="bk/foot_site">
        <site pos="-0.21425 -0.0779806 0" quat="0.664463 0.664463 -0.241845 -0.241845" size="0.005"/>
      </default>
      <default class="bk/foot">
        <!-- the only colliding geoms: contype 0 / conaffinity 1, so feet touch the floor, not each other -->
        <geom type="sphere" size="0.0175" pos="-0.21425 -0.0779806 0" group="3" contype="0" conaffinity="1"
          condim="3" friction="0.8 0.02 0.01" solref="0.02 1" solimp="0.015 1 0.031 0.5 2" rgba="1 0 0 1"/>
      </default>
      <default class="bk/foot_visual">
        <geom type="sphere" size="0.02" pos="-0.21425 -0.0779806 0" rgba="0.231373 0.380392 0.705882 1"/>
      </default>
    </default>
  </default>

  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072"/>
    <texture type="2d" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
      markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="5 5" reflectance="0.2"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 1.5" dir="0 0 -1" directional="true"/>
    <camera name="default" pos="0.846 -1.465 0.916" xyaxes="0.866 0.500 0.000 -0.171 0.296 0.940"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="groundplane" contype="1" conaffinity="1"
      condim="3" friction="1 0.005 0.0001"/>

    <body name="torso" childclass="bk" pos="0 0 0.28">
      <freejoint name="torso"/>
      <camera name="track" pos="1.958 -2.348 0.591" xyaxes="0.768 0.641 0.000 -0.101 0.122 0.987" mode="trackcom"/>
      <inertial pos="0.0055238 -0.000354563 0.00835899" quat="-0.00150849 0.694899 -0.000198355 0.719106"
        mass="6.04352" diaginertia="0.144664 0.12027 0.0511405"/>
      <!-- body shell, head with camera, carrying handle -->
      <geom name="torso_shell" class="bk/torso" type="box" size="0.205 0.062 0.052" pos="0 -0.0005 0.005"/>
      <geom name="torso_head" class="bk/torso" type="box" size="0.035 0.055 0.04" pos="0.24 -0.0005 0.02"
        rgba="0.3 0.3 0.35 1"/>
      <geom name="torso_camera" class="bk/torso" type="box" size="0.012 0.045 0.013" pos="0.28 -0.0005 0.045"
        rgba="0.1 0.1 0.1 1"/>
      <geom name="torso_handle" class="bk/torso" type="capsule" size="0.008" fromto="0.0 -0.0005 0.06 0.0 -0.0005 0.12"/>
      <geom name="torso_handle_bar" class="bk/torso" type="capsule" size="0.008"
        fromto="-0.06 -0.0005 0.12 0.08 -0.0005 0.12"/>
      <site name="imu_frame" pos="0.010715 -0.00025 -0.06"/>
      <site name="base_frame"/>

      <body name="leg_front_left" pos="0.171671 0.0892493 -9.8e-06" quat="1 -1 -1 1">
        <inertial pos="0.00547726 -0.000288034 -0.0602191" quat="0.999837 0.0103892 -0.0143715 -0.00325656"
          mass="0.787" diaginertia="0.00143831 0.00117023 0.00100011"/>
        <joint name="abduction_front_left" class="bk/abduction"/>
        <geom class="bk/abduction" type="cylinder" size="0.045 0.035" pos="0 0 -0.03"/>
        <body name="upper_leg_front_left" pos="0.03085 0 -0.065" quat="0 -1 0 1">
          <inertial pos="-0.0241397 0.00402429 -0.0453038" quat="0.0673193 0.647966 -0.00518142 0.75867"
            mass="1.155" diaginertia="0.00562022 0.00519471 0.0012633"/>
          <joint name="hip_front_left" class="bk/hip"/>
          <geom class="bk/upper_left" type="cylinder" size="0.045 0.025" pos="0 0 -0.02"/>
          <geom class="bk/upper_left" type="capsule" size="0.022" fromto="0 0 -0.0696 -0.19 0 -0.0696"/>
          <body name="lower_leg_front_left" pos="-0.19 0 -0.069575" quat="0 0 1 0">
            <inertial pos="-0.0895493 -0.0301957 -3.02082e-08" quat="-0.101465 0.699789 0.101465 0.699789"
              mass="0.171238" diaginertia="0.00137406 0.00135746 3.05521e-05"/>
            <joint name="knee_front_left" class="bk/knee"/>
            <geom class="bk/lower"/>
            <geom class="bk/foot_visual"/>
            <geom name="foot_front_left" class="bk/foot"/>
            <site name="foot_front_left" class="bk/foot_site"/>
          </body>
        </body>
      </body>

      <body name="leg_hind_left" pos="-0.171829 0.0892493 -9.8e-06" quat="1 -1 -1 1">
        <inertial pos="0.00547726 0.000288034 0.0602191" quat="0.999837 0.0103892 0.0143715 0.00325656"
          mass="0.787" diaginertia="0.00143831 0.00117023 0.00100011"/>
        <joint name="abduction_hind_left" class="bk/abduction"/>
        <geom class="bk/abduction" type="cylinder" size="0.045 0.035" pos="0 0 0.03"/>
        <body name="upper_leg_hind_left" pos="0.03085 0 0.065" quat="0 1 0 -1">
          <inertial pos="-0.0241397 0.00402429 -0.0453038" quat="0.0673193 0.647966 -0.00518142 0.75867"
            mass="1.155" diaginertia="0.00562022 0.00519471 0.0012633"/>
          <joint name="hip_hind_left" class="bk/hip"/>
          <geom class="bk/upper_left" type="cylinder" size="0.045 0.025" pos="0 0 -0.02"/>
          <geom class="bk/upper_left" type="capsule" size="0.022" fromto="0 0 -0.0699 -0.19 0 -0.0699"/>
          <body name="lower_leg_hind_left" pos="-0.19 0 -0.069925" quat="0 0 1 0">
            <inertial pos="-0.0895493 -0.0301957 -3.02082e-08" quat="-0.101465 0.699789 0.101465 0.699789"
              mass="0.171238" diaginertia="0.00137406 0.00135746 3.05521e-05"/>
            <joint name="knee_hind_left" class="bk/knee"/>
            <geom class="bk/lower"/>
            <geom class="bk/foot_visual"/>
            <geom name="foot_hind_left" class="bk/foot"/>
            <site name="foot_hind_left" class="bk/foot_site"/>
          </body>
        </body>
      </body>

      <body name="leg_front_right" pos="0.171671 -0.0907507 -9.8e-06" quat="1 -1 1 -1">
        <inertial pos="0.00547726 0.000288034 0.0602191" quat="0.999837 0.0103892 0.0143715 0.00325656"
          mass="0.787" diaginertia="0.00143831 0.00117023 0.00100011"/>
        <joint name="abduction_front_right" class="bk/abduction"/>
        <geom class="bk/abduction" type="cylinder" size="0.045 0.035" pos="0 0 0.03"/>
        <body name="upper_leg_front_right" pos="0.03085 0 0.065" quat="0 -1 0 -1">
          <inertial pos="-0.0241393 0.00324567 0.0453036" quat="-0.00604983 0.756969 -0.0854547 0.64781"
            mass="1.155" diaginertia="0.00563107 0.00519539 0.00126472"/>
          <joint name="hip_front_right" class="bk/hip"/>
          <geom class="bk/upper_right" type="cylinder" size="0.045 0.025" pos="0 0 0.02"/>
          <geom class="bk/upper_right" type="capsule" size="0.022" fromto="0 0 0.0696 -0.19 0 0.0696"/>
          <body name="lower_leg_front_right" pos="-0.19 0 0.069575" quat="0 0 -1 0">
            <inertial pos="-0.0895493 -0.0301957 -3.02082e-08" quat="-0.101465 0.699789 0.101465 0.699789"
              mass="0.171238" diaginertia="0.00137406 0.00135746 3.05521e-05"/>
            <joint name="knee_front_right" class="bk/knee"/>
            <geom class="bk/lower"/>
            <geom class="bk/foot_visual"/>
            <geom name="foot_front_right" class="bk/foot"/>
            <site name="foot_front_right" class="bk/foot_site"/>
          </body>
        </body>
      </body>

      <body name="leg_hind_right" pos="-0.171829 -0.0907507 -9.8e-06" quat="1 -1 1 -1">
        <inertial pos="0.00547726 -0.000288034 -0.0600191" quat="0.999837 0.0103892 -0.0143715 -0.00325656"
          mass="0.787" diaginertia="0.00143831 0.00117023 0.00100011"/>
        <joint name="abduction_hind_right" class="bk/abduction"/>
        <geom class="bk/abduction" type="cylinder" size="0.045 0.035" pos="0 0 -0.03"/>
        <body name="upper_leg_hind_right" pos="0.03085 0 -0.0648" quat="0 1 0 1">
          <inertial pos="-0.0241393 0.00324567 0.0453036" quat="-0.00604983 0.756969 -0.0854547 0.64781"
            mass="1.155" diaginertia="0.00563107 0.00519539 0.00126472"/>
          <joint name="hip_hind_right" class="bk/hip"/>
          <geom class="bk/upper_right" type="cylinder" size="0.045 0.025" pos="0 0 0.02"/>
          <geom class="bk/upper_right" type="capsule" size="0.022" fromto="0 0 0.0696 -0.19 0 0.0696"/>
          <body name="lower_leg_hind_right" pos="-0.19 0 0.069575" quat="0 0 -1 0">
            <inertial pos="-0.0895493 -0.0301957 -3.02082e-08" quat="-0.101465 0.699789 0.101465 0.699789"
              mass="0.171238" diaginertia="0.00137406 0.00135746 3.05521e-05"/>
            <joint name="knee_hind_right" class="bk/knee"/>
            <geom class="bk/lower"/>
            <geom class="bk/foot_visual"/>
            <geom name="foot_hind_right" class="bk/foot"/>
            <site name="foot_hind_right" class="bk/foot_site"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="abduction_front_left" class="bk/abduction" joint="abduction_front_left"/>
    <general name="hip_front_left" class="bk/hip" joint="hip_front_left"/>
    <general name="knee_front_left" class="bk/knee" joint="knee_front_left"/>
    <general name="abduction_hind_left" class="bk/abduction" joint="abduction_hind_left"/>
    <general name="hip_hind_left" class="bk/hip" joint="hip_hind_left"/>
    <general name="knee_hind_left" class="bk/knee" joint="knee_hind_left"/>
    <general name="abduction_front_right" class="bk/abduction" joint="abduction_front_right"/>
    <general name="hip_front_right" class="bk/hip" joint="hip_front_right"/>
    <general name="knee_front_right" class="bk/knee" joint="knee_front_right"/>
    <general name="abduction_hind_right" class="bk/abduction" joint="abduction_hind_right"/>
    <general name="hip_hind_right" class="bk/hip" joint="hip_hind_right"/>
    <general name="knee_hind_right" class="bk/knee" joint="knee_hind_right"/>
  </actuator>

  <sensor>
    <gyro name="gyro" site="imu_frame"/>
    <velocimeter name="local_linvel" site="imu_frame"/>
    <accelerometer name="accelerometer" site="imu_frame"/>
    <framepos name="global_position" objtype="site" objname="imu_frame"/>
    <framezaxis name="upvector" objtype="site" objname="imu_frame"/>
    <framelinvel name="global_linvel" objtype="site" objname="imu_frame"/>
    <frameangvel name="global_angvel" objtype="site" objname="imu_frame"/>
    <framequat name="orientation" objtype="site" objname="imu_frame"/>
    <framepos name="foot_pos_front_left" objtype="site" objname="foot_front_left"/>
    <framepos name="foot_pos_hind_left" objtype="site" objname="foot_hind_left"/>
    <framepos name="foot_pos_front_right" objtype="site" objname="foot_front_right"/>
    <framepos name="foot_pos_hind_right" objtype="site" objname="foot_hind_right"/>
  </sensor>

  <keyframe>
    <key name="home" qpos="0 0 0.28 1 0 0 0 0 0.5 1.0 0 0.5 1.0 0 0.5 1.0 0 0.5 1.0"
      ctrl="0 0.5 1.0 0 0.5 1.0 0 0.5 1.0 0 0.5 1.0"/>
  </keyframe>
</mujoco>
