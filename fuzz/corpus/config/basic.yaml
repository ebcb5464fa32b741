robot: configs/icub_crawler.yaml
episode:
  duration: 5.0
  dt: 0.004
list: [1, 2.5, -3, .nan, true]
