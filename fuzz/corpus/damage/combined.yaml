# Paper damage 4: damages 2 and 3 together (locked hip + locked shoulder + angled elbow).
name: combined
description: left hip pitch locked at 1.3 rad, right shoulder pitch at -1.4 rad, right elbow bent at 1.2 rad
changes:
  - {type: lock_joint, joint: l_hip_pitch, angle: 1.3}
  - {type: lock_joint, joint: r_shoulder_pitch, angle: -1.4}
  - {type: lock_joint, joint: r_elbow, angle: 1.2}
