name: named
mass: {scale: 1.1, bodies: [torso]}
joint_armature: {scale: {uniform: [0.9, 1.1]}, joints: [l_knee]}
torque_limit: {scale: 0.9, actuators: [r_knee]}
ground: {solimp: [0.9, 0.95, 0.001, 0.5, 2]}
terrain: {slope: -3}
