algorithm: site-delta
delta: 0.05
kappa: 0.1
allow_repeats: true
speed_scale: 0.3
signal_variance: 2
