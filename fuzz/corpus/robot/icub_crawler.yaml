# The iCub-like crawler (docs/robot.md). Paths are relative to this file.
name: icub_crawler
model: ../models/icub_crawler.xml
keyframe: crawl                 # initial state; joint angles here are the controller's posture
speed_body: torso               # floating base whose displacement is the speed
forward_axis: [0, 0, 1]         # torso z (the spine, towards the head) projected on the floor = heading
ground_geoms: [floor]
frequency: [0.5, 1.5]           # Hz, gait frequency for parameter 0 and 1

# Controlled joints, in parameter order: (amplitude, phase, offset) per joint, then frequency.
# amplitude: rad at parameter 1; offset: the posture +- this many rad (docs/controller.md).
joints:
  - {name: l_shoulder_pitch, amplitude: 0.45, offset: 0.15}
  - {name: l_shoulder_roll, amplitude: 0.15, offset: 0.10}
  - {name: l_elbow, amplitude: 0.35, offset: 0.15}
  - {name: r_shoulder_pitch, amplitude: 0.45, offset: 0.15}
  - {name: r_shoulder_roll, amplitude: 0.15, offset: 0.10}
  - {name: r_elbow, amplitude: 0.35, offset: 0.15}
  - {name: l_hip_pitch, amplitude: 0.45, offset: 0.15}
  - {name: l_hip_roll, amplitude: 0.15, offset: 0.08}
  - {name: l_knee, amplitude: 0.35, offset: 0.15}
  - {name: r_hip_pitch, amplitude: 0.45, offset: 0.15}
  - {name: r_hip_roll, amplitude: 0.15, offset: 0.08}
  - {name: r_knee, amplitude: 0.35, offset: 0.15}

# The descriptor: fraction of control steps in which each limb touches the ground.
contact_groups:
  left_arm: [l_upper_arm, l_forearm, l_hand]
  right_arm: [r_upper_arm, r_forearm, r_hand]
  left_leg: [l_thigh, l_shank, l_foot]
  right_leg: [r_thigh, r_shank, r_foot]

episode:
  duration: 5.0            # s measured
  settle: 0.5              # s holding the posture first (not measured)
  ramp: 0.5                # s for the controller to ramp up
  safety_percentile: 0.95  # safety = 95th percentile of the per-step summed normal force (body weights)

validity:
  body: torso
  down_axis: [1, 0, 0]     # the belly points at the floor when crawling
  min_down_cos: 0.0        # flipped once the belly faces sideways or up
  min_height: 0.08         # m
  max_height: 1.5          # m
  max_speed: 5.0           # m/s
  max_joint_speed: 60.0    # rad/s

# Replicate noise (used with --noise; map building uses none).
noise:
  initial_joint_std: 0.02
  initial_yaw_std: 0.02
  friction_range: 0.1
  speed_std: 0.05
  safety_std: 0.02

# The reference gait: a trot (left arm with right leg, right arm with left leg, half a cycle apart)
# at 1.05 Hz; docs/controller.md explains each value. Layout per joint: amplitude, phase, offset.
reference: [0.7, 0.0, 0.55,   0.0, 0.0, 0.5,   0.7, 0.55, 0.65,    # left arm: shoulder pitch, roll, elbow
            0.7, 0.5, 0.55,   0.0, 0.5, 0.5,   0.7, 0.05, 0.65,    # right arm
            0.9, 0.5, 0.3,    0.0, 0.5, 0.5,   0.8, 0.0, 0.55,     # left leg: hip pitch, roll, knee
            0.9, 0.0, 0.3,    0.0, 0.0, 0.5,   0.8, 0.5, 0.55,     # right leg
            0.55]                                                  # frequency

damages:
  locked_shoulder: damages/locked_shoulder.yaml
  locked_hip: damages/locked_hip.yaml
  locked_shoulder_angled_elbow: damages/locked_shoulder_angled_elbow.yaml
  combined: damages/combined.yaml
