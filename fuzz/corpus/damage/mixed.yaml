name: x
changes:
  - {type: scale_torque, actuator: l_knee, factor: 0.5}
  - {type: shorten_segment, body: l_shank, factor: 0.5}
  - {type: remove_segment, body: r_hand}
