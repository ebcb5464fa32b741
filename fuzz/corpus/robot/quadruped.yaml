# A small 4-legged test robot, defined by files only (tests/sim/test_second_robot.cpp).
name: quadruped
model: ../models/quadruped.xml
speed_body: base
forward_axis: [1, 0, 0]
ground_geoms: [floor]
frequency: [1.0, 2.0]
joints:
  - {name: fl_hip, amplitude: 0.4, offset: 0.1}
  - {name: fl_knee, amplitude: 0.3, offset: 0.1}
  - {name: fr_hip, amplitude: 0.4, offset: 0.1}
  - {name: fr_knee, amplitude: 0.3, offset: 0.1}
  - {name: hl_hip, amplitude: 0.4, offset: 0.1}
  - {name: hl_knee, amplitude: 0.3, offset: 0.1}
  - {name: hr_hip, amplitude: 0.4, offset: 0.1}
  - {name: hr_knee, amplitude: 0.3, offset: 0.1}
contact_groups:
  front_left: [fl_shin]
  front_right: [fr_shin]
  hind_left: [hl_shin]
  hind_right: [hr_shin]
episode: {duration: 2.0, settle: 0.3, ramp: 0.3}
validity: {down_axis: [0, 0, -1], min_down_cos: 0.3, min_height: 0.05}


