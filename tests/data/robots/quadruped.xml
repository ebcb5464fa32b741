<!-- A small 4-legged test robot (8 actuated joints): proves a robot needs only YAML + MJCF. -->
<mujoco model="quadruped">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.005" iterations="30"/>
  <default>
    <joint damping="0.5" armature="0.01" limited="true" range="-1.2 1.2"/>
    <geom contype="1" conaffinity="0" condim="3" friction="0.9 0.005 0.0001"/>
    <position kp="40" ctrllimited="true" ctrlrange="-1.2 1.2" forcelimited="true" forcerange="-15 15"/>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1" contype="0" conaffinity="1"/>
    <body name="base" pos="0 0 0.25">
      <freejoint name="root"/>
      <geom name="base" type="box" size="0.2 0.1 0.04" mass="3"/>
      <body name="fl_thigh" pos="0.18 0.12 0">
        <joint name="fl_hip" axis="0 1 0"/>
        <geom name="fl_thigh" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.02" mass="0.3"/>
        <body name="fl_shin" pos="0 0 -0.12">
          <joint name="fl_knee" axis="0 1 0"/>
          <geom name="fl_shin" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.018" mass="0.2"/>
        </body>
      </body>
      <body name="fr_thigh" pos="0.18 -0.12 0">
        <joint name="fr_hip" axis="0 1 0"/>
        <geom name="fr_thigh" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.02" mass="0.3"/>
        <body name="fr_shin" pos="0 0 -0.12">
          <joint name="fr_knee" axis="0 1 0"/>
          <geom name="fr_shin" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.018" mass="0.2"/>
        </body>
      </body>
      <body name="hl_thigh" pos="-0.18 0.12 0">
        <joint name="hl_hip" axis="0 1 0"/>
        <geom name="hl_thigh" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.02" mass="0.3"/>
        <body name="hl_shin" pos="0 0 -0.12">
          <joint name="hl_knee" axis="0 1 0"/>
          <geom name="hl_shin" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.018" mass="0.2"/>
        </body>
      </body>
      <body name="hr_thigh" pos="-0.18 -0.12 0">
        <joint name="hr_hip" axis="0 1 0"/>
        <geom name="hr_thigh" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.02" mass="0.3"/>
        <body name="hr_shin" pos="0 0 -0.12">
          <joint name="hr_knee" axis="0 1 0"/>
          <geom name="hr_shin" type="capsule" fromto="0 0 0 0 0 -0.12" size="0.018" mass="0.2"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="fl_hip" joint="fl_hip"/>
    <position name="fl_knee" joint="fl_knee"/>
    <position name="fr_hip" joint="fr_hip"/>
    <position name="fr_knee" joint="fr_knee"/>
    <position name="hl_hip" joint="hl_hip"/>
    <position name="hl_knee" joint="hl_knee"/>
    <position name="hr_hip" joint="hr_hip"/>
    <position name="hr_knee" joint="hr_knee"/>
  </actuator>
</mujoco>
