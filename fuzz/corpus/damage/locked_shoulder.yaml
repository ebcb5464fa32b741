# Paper damage 1: a locked shoulder joint. The right shoulder pitch is stuck at its crawl angle,
# so the right arm still props the robot but cannot swing.
name: locked_shoulder
description: right shoulder pitch locked at the crawl angle (-1.4 rad)
changes:
  - {type: lock_joint, joint: r_shoulder_pitch, angle: -1.4}
