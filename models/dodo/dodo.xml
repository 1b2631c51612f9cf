<!--
  Dodo: a plausible 12-DOF torque-controlled biped for poise (MuJoCo 2.2.2 MJCF).
  Not a CAD model; see README.md for the design figures and the measured model data.

  Frames: world x forward, y left, z up. Left leg is +y (prefix l_), right leg -y (prefix r_).
  At qpos = 0 the legs are straight and the soles lie on the floor (torso centre at z = 0.54).
  Pitch joints (axis +y): hip pitch < 0 swings the thigh forward (flexion), knee > 0 flexes the
  knee (shank swings back), ankle pitch < 0 points the toes up relative to the shank (dorsiflexion).
  Roll joints (axis +x): positive rolls the foot towards +y (left abduction, right adduction).
  Yaw joints (axis +z): positive turns the toes to the left.
  Inertia: computed by the compiler from the geoms (geom mass attributes, inertiafromgeom="true").
-->
<mujoco model="dodo">
  <compiler angle="radian" autolimits="true" inertiafromgeom="true"/>

  <!-- Elliptic friction cones with impratio 10: friction ten times stiffer than the normal
       contact, so a sole loaded on two corners (centre of pressure at a toe corner under a
       sustained diagonal push) does not creep (2 mm/s with pyramidal cones). -->
  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10" solver="Newton"
          iterations="50" tolerance="1e-10"/>

  <size njmax="500" nconmax="100"/>

  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.6 0.6 0.6" specular="0.1 0.1 0.1"/>
    <quality shadowsize="4096" offsamples="4"/>
    <map znear="0.01" zfar="50"/>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <texture name="skybox" type="skybox" builtin="gradient" rgb1="0.45 0.6 0.75" rgb2="0.05 0.05 0.1"
             width="512" height="3072"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.15 0.2 0.25" rgb2="0.25 0.3 0.35"
             width="512" height="512" mark="edge" markrgb="0.35 0.4 0.45"/>
    <material name="grid" texture="grid" texrepeat="8 8" texuniform="true" reflectance="0.15"/>
    <material name="torso" rgba="0.22 0.23 0.25 1" specular="0.3" shininess="0.3"/>
    <material name="motor" rgba="0.35 0.37 0.40 1" specular="0.4" shininess="0.5"/>
    <material name="link" rgba="0.78 0.80 0.83 1" specular="0.3" shininess="0.3"/>
    <material name="accent" rgba="0.90 0.45 0.10 1" specular="0.3" shininess="0.3"/>
    <material name="foot" rgba="0.12 0.12 0.13 1" specular="0.1" shininess="0.1"/>
  </asset>

  <default>
    <!-- No geom collides unless enabled below. -->
    <geom contype="0" conaffinity="0" condim="3" friction="0.9 0.005 0.0001"/>
    <joint type="hinge" limited="true" damping="0.05" armature="0.01"/>
    <default class="ankle">
      <joint armature="0.005"/>
    </default>
    <!-- The legs collide with each other, not with themselves or the floor: the left leg's geoms
         are contype 2 / conaffinity 4, the right leg's contype 4 / conaffinity 2, so a swing foot
         that reaches across meets the stance leg instead of passing through it. -->
    <default class="left_leg">
      <geom contype="2" conaffinity="4"/>
    </default>
    <default class="right_leg">
      <geom contype="4" conaffinity="2"/>
    </default>
    <!-- Colliding geoms: contype 1 / conaffinity 0, so they only touch the floor (conaffinity 1). -->
    <!-- solimp 0.99-0.999 (MuJoCo's default 0.9-0.95): a harder contact impedance, so that a
         held tangential load does not make the soles creep (soft friction slips at a speed
         proportional to the load otherwise: 4 mm/s at 2.5 N on a lightly loaded sole). -->
    <default class="collider">
      <geom contype="1" conaffinity="0" condim="3" friction="0.9 0.005 0.0001"
            solimp="0.99 0.999 0.001"/>
      <!-- the soles touch the floor and the other leg -->
      <default class="left_sole">
        <geom contype="3" conaffinity="4"/>
      </default>
      <default class="right_sole">
        <geom contype="5" conaffinity="2"/>
      </default>
    </default>
  </default>

  <worldbody>
    <light name="sun" pos="1 -1 3" dir="-0.3 0.3 -1" directional="true" castshadow="true"
           diffuse="0.7 0.7 0.7" specular="0.2 0.2 0.2"/>
    <light name="fill" pos="-1.5 1.5 2.5" dir="0.5 -0.5 -1" directional="true" castshadow="false"
           diffuse="0.25 0.25 0.25" specular="0 0 0"/>
    <geom name="floor" type="plane" size="0 0 0.05" pos="0 0 0" material="grid"
          contype="1" conaffinity="1" condim="3" friction="0.9 0.005 0.0001"
          solimp="0.99 0.999 0.001"/>

    <body name="torso" pos="0 0 0.54">
      <freejoint name="root"/>
      <!-- Camera: offset from the robot COM fixed in world, front-right at ~1.2 m. -->
      <camera name="track" mode="trackcom" pos="0.845 -0.85 0.024"
              xyaxes="0.7071 0.7071 0 -0.144 0.144 0.9787"/>
      <!-- Chassis + battery + electronics + the two hip-yaw motors (1.6 kg). -->
      <geom name="torso_geom" class="collider" type="box" size="0.10 0.125 0.06" mass="1.6"
            material="torso"/>
      <geom name="torso_stripe" type="box" size="0.101 0.126 0.008" pos="0 0 0.03" mass="0"
            material="accent"/>
      <site name="imu" pos="0 0 0" size="0.01" rgba="1 0 0 0.5"/>

      <!-- ================= left leg (+y) ================= -->
      <body name="l_hip_yaw_link" childclass="left_leg" pos="0 0.055 -0.065">
        <joint name="l_hip_yaw" axis="0 0 1" range="-0.5 0.8"/>
        <geom name="l_hip_yaw_bracket" type="box" size="0.02 0.02 0.02" pos="0 0 -0.02" mass="0.05"
              material="link"/>
        <!-- hip roll motor, coaxial with the roll axis, behind it -->
        <geom name="l_hip_roll_motor" type="cylinder" size="0.032 0.02" pos="-0.045 0 -0.04"
              zaxis="1 0 0" mass="0.17" material="motor"/>
        <body name="l_hip_roll_link" pos="0 0 -0.04">
          <joint name="l_hip_roll" axis="1 0 0" range="-0.3 0.6"/>
          <!-- hip pitch motor, coaxial with the pitch axis -->
          <geom name="l_hip_pitch_motor" type="cylinder" size="0.038 0.025" zaxis="0 1 0"
                mass="0.25" material="motor"/>
          <body name="l_thigh" pos="0 0 0">
            <joint name="l_hip_pitch" axis="0 1 0" range="-1.6 0.8"/>
            <geom name="l_thigh_geom" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.02" mass="0.10"
                  material="link"/>
            <!-- knee motor high on the thigh (belt/linkage drive) -->
            <geom name="l_knee_motor" type="cylinder" size="0.035 0.025" pos="0 0 -0.06"
                  zaxis="0 1 0" mass="0.20" material="motor"/>
            <body name="l_shank" pos="0 0 -0.2">
              <joint name="l_knee" axis="0 1 0" range="0 2.4"/>
              <geom name="l_shank_geom" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.016" mass="0.08"
                    material="link"/>
              <!-- the two ankle motors high on the shank (linkage drive) -->
              <geom name="l_ankle_motors" type="box" size="0.025 0.03 0.025" pos="0 0 -0.05"
                    mass="0.15" material="motor"/>
              <body name="l_ankle_link" pos="0 0 -0.2">
                <joint name="l_ankle_pitch" class="ankle" axis="0 1 0" range="-0.9 0.9"/>
                <geom name="l_ankle_geom" type="box" size="0.015 0.02 0.015" mass="0.08"
                      material="link"/>
                <body name="l_foot" pos="0 0 0">
                  <joint name="l_ankle_roll" class="ankle" axis="1 0 0" range="-0.4 0.4"/>
                  <geom name="l_foot_bracket" type="box" size="0.02 0.012 0.012" pos="0 0 -0.015"
                        mass="0.03" material="link"/>
                  <geom name="l_sole_geom" class="left_sole" type="box" size="0.075 0.0375 0.004"
                        pos="0.01 0 -0.031" mass="0.10" material="foot"/>
                  <site name="l_sole" pos="0.01 0 -0.035" size="0.005" rgba="0 1 0 0.5"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- ================= right leg (-y) ================= -->
      <body name="r_hip_yaw_link" childclass="right_leg" pos="0 -0.055 -0.065">
        <joint name="r_hip_yaw" axis="0 0 1" range="-0.8 0.5"/>
        <geom name="r_hip_yaw_bracket" type="box" size="0.02 0.02 0.02" pos="0 0 -0.02" mass="0.05"
              material="link"/>
        <geom name="r_hip_roll_motor" type="cylinder" size="0.032 0.02" pos="-0.045 0 -0.04"
              zaxis="1 0 0" mass="0.17" material="motor"/>
        <body name="r_hip_roll_link" pos="0 0 -0.04">
          <joint name="r_hip_roll" axis="1 0 0" range="-0.6 0.3"/>
          <geom name="r_hip_pitch_motor" type="cylinder" size="0.038 0.025" zaxis="0 1 0"
                mass="0.25" material="motor"/>
          <body name="r_thigh" pos="0 0 0">
            <joint name="r_hip_pitch" axis="0 1 0" range="-1.6 0.8"/>
            <geom name="r_thigh_geom" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.02" mass="0.10"
                  material="link"/>
            <geom name="r_knee_motor" type="cylinder" size="0.035 0.025" pos="0 0 -0.06"
                  zaxis="0 1 0" mass="0.20" material="motor"/>
            <body name="r_shank" pos="0 0 -0.2">
              <joint name="r_knee" axis="0 1 0" range="0 2.4"/>
              <geom name="r_shank_geom" type="capsule" fromto="0 0 0 0 0 -0.2" size="0.016" mass="0.08"
                    material="link"/>
              <geom name="r_ankle_motors" type="box" size="0.025 0.03 0.025" pos="0 0 -0.05"
                    mass="0.15" material="motor"/>
              <body name="r_ankle_link" pos="0 0 -0.2">
                <joint name="r_ankle_pitch" class="ankle" axis="0 1 0" range="-0.9 0.9"/>
                <geom name="r_ankle_geom" type="box" size="0.015 0.02 0.015" mass="0.08"
                      material="link"/>
                <body name="r_foot" pos="0 0 0">
                  <joint name="r_ankle_roll" class="ankle" axis="1 0 0" range="-0.4 0.4"/>
                  <geom name="r_foot_bracket" type="box" size="0.02 0.012 0.012" pos="0 0 -0.015"
                        mass="0.03" material="link"/>
                  <geom name="r_sole_geom" class="right_sole" type="box" size="0.075 0.0375 0.004"
                        pos="0.01 0 -0.031" mass="0.10" material="foot"/>
                  <site name="r_sole" pos="0.01 0 -0.035" size="0.005" rgba="0 1 0 0.5"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="l_hip_yaw" joint="l_hip_yaw" gear="1" ctrlrange="-27 27" ctrllimited="true"/>
    <motor name="l_hip_roll" joint="l_hip_roll" gear="1" ctrlrange="-27 27" ctrllimited="true"/>
    <motor name="l_hip_pitch" joint="l_hip_pitch" gear="1" ctrlrange="-27 27" ctrllimited="true"/>
    <motor name="l_knee" joint="l_knee" gear="1" ctrlrange="-27 27" ctrllimited="true"/>
    <motor name="l_ankle_pitch" joint="l_ankle_pitch" gear="1" ctrlrange="-9 9" ctrllimited="true"/>
    <motor name="l_ankle_roll" joint="l_ankle_roll" gear="1" ctrlrange="-9 9" ctrllimited="true"/>
    <motor name="r_hip_yaw" joint="r_hip_yaw" gear="1" ctrlrange="-27 27" ctrllimited="true"/>
    <motor name="r_hip_roll" joint="r_hip_roll" gear="1" ctrlrange="-27 27" ctrllimited="true"/>
    <motor name="r_hip_pitch" joint="r_hip_pitch" gear="1" ctrlrange="-27 27" ctrllimited="true"/>
    <motor name="r_knee" joint="r_knee" gear="1" ctrlrange="-27 27" ctrllimited="true"/>
    <motor name="r_ankle_pitch" joint="r_ankle_pitch" gear="1" ctrlrange="-9 9" ctrllimited="true"/>
    <motor name="r_ankle_roll" joint="r_ankle_roll" gear="1" ctrlrange="-9 9" ctrllimited="true"/>
  </actuator>

  <sensor>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_acc" site="imu"/>
  </sensor>

  <keyframe>
    <!-- torso z = 0.065 + 0.04 + 0.4 cos(0.3) + 0.035 = 0.5221346 (soles flat at z = 0) -->
    <key name="stand"
         qpos="0 0 0.5221346 1 0 0 0
               0 0 -0.3 0.6 -0.3 0
               0 0 -0.3 0.6 -0.3 0"
         qvel="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"
         ctrl="0 0 0 0 0 0 0 0 0 0 0 0"/>
  </keyframe>
</mujoco>
