adapt: {}
