# The paper's comparison (Papaspyros et al. 2016, Fig. 2): 4 maps x 4 damages x 3 algorithms x
# 20 replicates = 960 adaptations of 30 trials on the damaged simulated robot with per-trial noise.
#   safe-ite experiment --config experiments/paper.yaml --out results/paper --threads 2
# docs/experiment.md describes every key; hours of CPU (the four 30,000-evaluation maps dominate).
#
# Every choice names its source: [paper] the paper's text; [ite] Cully et al. 2015 and its code;
# [limbo] the authors' BO library (resibots/limbo), in which the paper's experiments were written;
# [ours] a choice the sources leave open (docs/adaptation.md explains each). Our own algorithms and
# today's alternatives to these choices are in experiments/safe-ite.yaml.
maps:
  config: ../configs/map_icub_crawler.yaml   # [ours] 30,000 evaluations, about 1,800 cells ([paper]: about 1,500)
  seeds: [1, 2, 3, 4]                        # [paper] 4 independently generated maps
  # [paper] one safety threshold for every map, "determined after conducting several preliminary
  # experiments". Its experiments are not public; our rule: the map config's percentile rule (the
  # median, docs/maps.md) over the elites of the four maps pooled, i.e. one force level of the
  # elites' distribution for every map. (A held-out alternative: `adapt: {thresholds: [X]}` with X
  # the `safe-ite map show` threshold of a map built with seed 0, which no run uses.)
  threshold: pooled
  # paths: [maps/map1.h5, ...]               # default: <out>/maps/map<k>.h5
damages: [locked_shoulder, locked_hip, locked_shoulder_angled_elbow, combined]   # [paper] its damages 1-4
algorithms: [ite, moite, site]   # [paper] IT&E, MO-IT&E, sIT&E
replicates: 20          # [paper] 20 runs per map
seed: 1                 # replicate r of map k gets seed + 1000 (k - 1) + (r - 1)
trials: 30              # [paper] 30 trials, no early stop
noise: true             # [ours] the robot file's per-trial noise (initial state, friction, measurement)
safety_measures: []     # [paper] one constraint: the map's safety measure (sum of contact forces)
adapt:
  kernel: squared_exponential   # [paper]
  length_scale: 0.1             # [paper] "sigma = 0.1": the length-scale of limbo's 2016 SE kernel
  signal_variance: 1.0          # [limbo] its SE kernel's signal variance is 1
  noise: 0.01                   # [paper] "GP noise value of 0.01" ([limbo]: a variance on the diagonal)
  kappa: 0.05                   # [ite] UCB's kappa
  # [paper] "we iterate over all the points in the behavior-performance map"; [ite] and [limbo] maximise
  # the acquisition over every cell of the archive, tried cells included.
  allow_repeats: true
  # [limbo] EHVI's reference point lies outside the objectives' range (its default (-11, -11)): the
  # most forceful cells of the map still add hypervolume. 20 BW is about 12 map-spreads (about 1.5 BW)
  # above the map's highest safety value (about 2.5 BW): MO-IT&E's second objective, (threshold - safety)
  # / spread, is about -12 there, near limbo's -11.
  reference: {speed: 0.0, safety: 20.0}
  speed_scale: 0                # [ours] speed GP units: the map's best speed
  constraint_scale: 0.25        # [ours] 0.25 BW of margin per constraint-GP unit
