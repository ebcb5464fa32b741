# Reality gap, terrain only, for the hexapod (docs/reality-gap.md): the nominal robot on a ground of
# small square steps (a heightfield, 15 cm squares, each at a height drawn in [0, height] m), to see a
# map's gaits on uneven ground apart from the model perturbations of the gap-* levels. The tripod
# reference over 3 draws at 1 cm: 0.26-0.27 m/s (0.275 on the plane), and a safety (peak ground
# force) of 4.7-5.2 BW against 2.77 on the plane: steps load single feet.
name: gap-steps
description: a ground of 15 cm square steps up to 0.5-1.5 cm high (heightfield), nothing else perturbed
terrain: {steps: {height: {uniform: [0.005, 0.015]}, width: 0.15}}
