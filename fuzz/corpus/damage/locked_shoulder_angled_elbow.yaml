# Paper damage 3: a locked shoulder and an angled elbow. The right shoulder pitch is locked at its
# crawl angle and the right elbow is stuck bent (1.2 rad instead of 0.45): the right arm is shorter.
name: locked_shoulder_angled_elbow
description: right shoulder pitch locked at -1.4 rad and right elbow locked bent at 1.2 rad
changes:
  - {type: lock_joint, joint: r_shoulder_pitch, angle: -1.4}
  - {type: lock_joint, joint: r_elbow, angle: 1.2}
