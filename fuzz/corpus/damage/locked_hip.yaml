# Paper damage 2: a locked hip joint. The left hip pitch is stuck at its crawl angle.
name: locked_hip
description: left hip pitch locked at the crawl angle (1.3 rad)
changes:
  - {type: lock_joint, joint: l_hip_pitch, angle: 1.3}
