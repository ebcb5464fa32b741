# A gap profile of the quadruped test robot, found by name (tests/pipeline/test_experiment_runner.cpp):
# every value drawn, so that runs with different seeds meet different robots.
name: gap-test
description: the test robot heavier or lighter, stickier or slipperier, 0-2 steps late
mass: {scale: {uniform: [0.8, 1.2]}}
friction: {scale: {uniform: [0.7, 1.3]}}
latency: {steps: {uniform: [0, 2]}}
sensor_noise: {speed_std: 0.05}
