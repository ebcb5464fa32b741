adapt: {algorithm: moite, reference: {speed: 0.0, safety: 2.5}, kernel: matern52}
safety_measures: [safety]
