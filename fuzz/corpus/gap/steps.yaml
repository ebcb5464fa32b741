name: steps
terrain: {slope: 1, steps: {height: 0.01, width: {uniform: [0.1, 0.3]}, seed: 5}}
