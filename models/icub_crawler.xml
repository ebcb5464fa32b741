<!--
  icub_crawler: an iCub-like humanoid (about 1.0 m standing, 26.7 kg) crawling on hands and knees.

  Link lengths and masses follow the iCub (sources and numbers in docs/robot.md). Joint conventions
  follow the iCub's: shoulder pitch < 0 swings the arm forward, shoulder/hip roll > 0 abducts, elbow > 0
  flexes, hip pitch > 0 flexes the thigh forward, knee < 0 flexes. Joint value 0 is the standing pose
  (arms hanging, legs straight); the bodies are written in the crawl posture and each joint's `ref` is
  its crawl angle, so qpos0 (what mujoco-simulate shows) is the crawl posture. Keyframe "crawl" is the
  same posture settled on the floor.

  Only robot-floor contacts are computed: robot geoms have contype 1 / conaffinity 0, the floor
  contype 0 / conaffinity 1, so no self-collisions are ever tested.
-->
<mujoco model="icub_crawler">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" iterations="30" tolerance="1e-8" cone="pyramidal" solver="Newton"/>
  <size njmax="300" nconmax="60"/>

  <default>
    <joint damping="1.0" armature="0.05" limited="true"/>
    <geom contype="1" conaffinity="0" condim="3" friction="0.9 0.005 0.0001" rgba="0.85 0.85 0.8 1"/>
    <position ctrllimited="true" forcelimited="true"/>
    <default class="arm">
      <position kp="120"/>
    </default>
    <default class="leg">
      <position kp="200"/>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.25 0.3 0.35" rgb2="0.35 0.4 0.45"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="20 20 0.1" material="grid" contype="0" conaffinity="1"/>

    <!-- Torso frame: origin between the hips, z along the spine, x out of the belly, y to the left.
         Pitched forward by 1.4 rad: belly down, head forward. -->
    <body name="torso" pos="0 0 0.266" euler="0 1.37 0">
      <freejoint name="root"/>
      <geom name="pelvis" type="box" pos="0 0 0.02" size="0.06 0.09 0.05" mass="3.0" rgba="0.3 0.3 0.35 1"/>
      <geom name="chest" type="box" pos="0 0 0.20" size="0.07 0.11 0.12" mass="8.5" rgba="0.3 0.3 0.35 1"/>
      <geom name="head" type="sphere" pos="0.01 0 0.43" size="0.09" mass="2.2"/>

      <!-- left arm -->
      <body name="l_shoulder" pos="0 0.115 0.29" euler="0 -1.4 0">
        <joint name="l_shoulder_pitch" axis="0 1 0" range="-1.66 0.17" ref="-1.4"/>
        <geom name="l_shoulder_link" type="sphere" size="0.035" mass="0.3"/>
        <body name="l_upper_arm" euler="0.12 0 0">
          <joint name="l_shoulder_roll" axis="1 0 0" range="-0.2 1.6" ref="0.12"/>
          <geom name="l_upper_arm" type="capsule" fromto="0 0 0 0 0 -0.152" size="0.032" mass="1.2"/>
          <body name="l_forearm" pos="0 0 -0.152" euler="0 -0.45 0">
            <joint name="l_elbow" axis="0 -1 0" range="0.26 1.83" ref="0.45"/>
            <geom name="l_forearm" type="capsule" fromto="0 0 0 0 0 -0.137" size="0.027" mass="0.9"/>
            <geom name="l_hand" type="sphere" pos="0 0 -0.16" size="0.035" mass="0.25"/>
          </body>
        </body>
      </body>

      <!-- right arm (roll axes mirrored so that roll > 0 abducts) -->
      <body name="r_shoulder" pos="0 -0.115 0.29" euler="0 -1.4 0">
        <joint name="r_shoulder_pitch" axis="0 1 0" range="-1.66 0.17" ref="-1.4"/>
        <geom name="r_shoulder_link" type="sphere" size="0.035" mass="0.3"/>
        <body name="r_upper_arm" euler="-0.12 0 0">
          <joint name="r_shoulder_roll" axis="-1 0 0" range="-0.2 1.6" ref="0.12"/>
          <geom name="r_upper_arm" type="capsule" fromto="0 0 0 0 0 -0.152" size="0.032" mass="1.2"/>
          <body name="r_forearm" pos="0 0 -0.152" euler="0 -0.45 0">
            <joint name="r_elbow" axis="0 -1 0" range="0.26 1.83" ref="0.45"/>
            <geom name="r_forearm" type="capsule" fromto="0 0 0 0 0 -0.137" size="0.027" mass="0.9"/>
            <geom name="r_hand" type="sphere" pos="0 0 -0.16" size="0.035" mass="0.25"/>
          </body>
        </body>
      </body>

      <!-- left leg -->
      <body name="l_hip" pos="0 0.068 0" euler="0 -1.3 0">
        <joint name="l_hip_pitch" axis="0 -1 0" range="-0.52 2.1" ref="1.3"/>
        <geom name="l_hip_link" type="sphere" size="0.04" mass="0.3"/>
        <body name="l_thigh" euler="0.08 0 0">
          <joint name="l_hip_roll" axis="1 0 0" range="-0.17 1.57" ref="0.08"/>
          <geom name="l_thigh" type="capsule" fromto="0 0 0 0 0 -0.224" size="0.042" mass="2.3"/>
          <body name="l_shank" pos="0 0 -0.224" euler="0 1.55 0">
            <joint name="l_knee" axis="0 -1 0" range="-2.1 0.0" ref="-1.55"/>
            <geom name="l_shank" type="capsule" fromto="0 0 0 0 0 -0.213" size="0.037" mass="1.3"/>
            <geom name="l_foot" type="capsule" fromto="0 0 -0.215 0 0 -0.245" size="0.025" mass="0.6"/>
          </body>
        </body>
      </body>

      <!-- right leg -->
      <body name="r_hip" pos="0 -0.068 0" euler="0 -1.3 0">
        <joint name="r_hip_pitch" axis="0 -1 0" range="-0.52 2.1" ref="1.3"/>
        <geom name="r_hip_link" type="sphere" size="0.04" mass="0.3"/>
        <body name="r_thigh" euler="-0.08 0 0">
          <joint name="r_hip_roll" axis="-1 0 0" range="-0.17 1.57" ref="0.08"/>
          <geom name="r_thigh" type="capsule" fromto="0 0 0 0 0 -0.224" size="0.042" mass="2.3"/>
          <body name="r_shank" pos="0 0 -0.224" euler="0 1.55 0">
            <joint name="r_knee" axis="0 -1 0" range="-2.1 0.0" ref="-1.55"/>
            <geom name="r_shank" type="capsule" fromto="0 0 0 0 0 -0.213" size="0.037" mass="1.3"/>
            <geom name="r_foot" type="capsule" fromto="0 0 -0.215 0 0 -0.245" size="0.025" mass="0.6"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Position servos; forcerange = torque limits close to the iCub's (docs/robot.md). -->
  <actuator>
    <position name="l_shoulder_pitch" joint="l_shoulder_pitch" class="arm" ctrlrange="-1.66 0.17" forcerange="-35 35"/>
    <position name="l_shoulder_roll" joint="l_shoulder_roll" class="arm" ctrlrange="-0.2 1.6" forcerange="-35 35"/>
    <position name="l_elbow" joint="l_elbow" class="arm" ctrlrange="0.26 1.83" forcerange="-20 20"/>
    <position name="r_shoulder_pitch" joint="r_shoulder_pitch" class="arm" ctrlrange="-1.66 0.17" forcerange="-35 35"/>
    <position name="r_shoulder_roll" joint="r_shoulder_roll" class="arm" ctrlrange="-0.2 1.6" forcerange="-35 35"/>
    <position name="r_elbow" joint="r_elbow" class="arm" ctrlrange="0.26 1.83" forcerange="-20 20"/>
    <position name="l_hip_pitch" joint="l_hip_pitch" class="leg" ctrlrange="-0.52 2.1" forcerange="-45 45"/>
    <position name="l_hip_roll" joint="l_hip_roll" class="leg" ctrlrange="-0.17 1.57" forcerange="-45 45"/>
    <position name="l_knee" joint="l_knee" class="leg" ctrlrange="-2.1 0.0" forcerange="-35 35"/>
    <position name="r_hip_pitch" joint="r_hip_pitch" class="leg" ctrlrange="-0.52 2.1" forcerange="-45 45"/>
    <position name="r_hip_roll" joint="r_hip_roll" class="leg" ctrlrange="-0.17 1.57" forcerange="-45 45"/>
    <position name="r_knee" joint="r_knee" class="leg" ctrlrange="-2.1 0.0" forcerange="-35 35"/>
  </actuator>

  <!-- The crawl posture settled on the floor (root pose after 2 s holding the posture). -->
  <keyframe>
    <key name="crawl" qpos="-0.0097 0 0.2647 0.7748 0 0.6322 0
                            -1.4 0.12 0.45  -1.4 0.12 0.45
                            1.3 0.08 -1.55  1.3 0.08 -1.55"/>
  </keyframe>
</mujoco>
