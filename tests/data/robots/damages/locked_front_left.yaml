name: locked_front_left
description: front left hip locked 0.5 rad back
changes:
  - {type: lock_joint, joint: fl_hip, angle: 0.5}
