#!/usr/bin/python3
"""Reference values for the safeite::gp / safeite::bo tests, computed independently with numpy (dense
solves) and mpmath (50-digit normal tails).

    /usr/bin/python3 scripts/gp_reference.py > tests/data/gp/reference.json

Conventions match docs/gp.md: the observations' covariance is K + (noise_variance + jitter * s_f^2) I,
posterior variances are of the latent f, prior mean values are given per input.
"""
import json
import sys

import mpmath as mp
import numpy as np


def kernel(kind, a, b, length_scales, signal_variance):
    ls = np.broadcast_to(np.asarray(length_scales, dtype=float), (a.shape[1],))
    diff = (a[:, None, :] - b[None, :, :]) / ls
    r2 = np.sum(diff * diff, axis=2)
    if kind == "squared_exponential":
        return signal_variance * np.exp(-0.5 * r2)
    r = np.sqrt(r2)
    return signal_variance * (1.0 + np.sqrt(5.0) * r + 5.0 / 3.0 * r2) * np.exp(-np.sqrt(5.0) * r)


def gp_case(rng, name, kind, length_scales, signal_variance, noise_variance, jitter, n, m, d):
    x = rng.uniform(size=(n, d))
    prior_x = rng.normal(size=n)
    y = prior_x + rng.normal(scale=0.5, size=n)
    xq = rng.uniform(size=(m, d))
    prior_q = rng.normal(size=m)
    k = kernel(kind, x, x, length_scales, signal_variance)
    k += (noise_variance + jitter * signal_variance) * np.eye(n)
    kq = kernel(kind, x, xq, length_scales, signal_variance)
    residual = y - prior_x
    alpha = np.linalg.solve(k, residual)
    mean = prior_q + kq.T @ alpha
    var = signal_variance - np.sum(kq * np.linalg.solve(k, kq), axis=0)
    _, logdet = np.linalg.slogdet(k)
    lml = -0.5 * residual @ alpha - 0.5 * logdet - 0.5 * n * np.log(2 * np.pi)
    return {
        "name": name, "kernel": kind, "length_scales": list(np.atleast_1d(length_scales)),
        "signal_variance": signal_variance, "noise_variance": noise_variance, "jitter": jitter,
        "x": x.tolist(), "y": y.tolist(), "prior_x": prior_x.tolist(),
        "xq": xq.tolist(), "prior_q": prior_q.tolist(),
        "mean": mean.tolist(), "variance": var.tolist(), "log_marginal_likelihood": float(lml),
    }


def normal_tails():
    mp.mp.dps = 50
    rows = []
    for z in [-1e6, -1e3, -40.0, -30.0, -25.0001, -24.999, -10.0, -5.0, -1.0001, -0.9999, 0.0, 1.0, 5.0,
              5.0001, 8.0, 30.0]:
        zz = mp.mpf(z)
        cdf = mp.ncdf(zz)
        h = mp.npdf(zz) + zz * cdf
        rows.append({"z": z, "log_cdf": float(mp.log(cdf)), "log_h": float(mp.log(h))})
    return rows


def main():
    rng = np.random.default_rng(20161129)
    cases = [
        gp_case(rng, "se_ard_5d", "squared_exponential", [0.3, 0.5, 0.4, 0.6, 0.7], 1.5, 0.01, 1e-10, 20, 15, 5),
        gp_case(rng, "matern52_iso_5d", "matern52", 0.4, 1.0, 0.001, 1e-10, 25, 12, 5),
        gp_case(rng, "se_iso_2d_noise_free", "squared_exponential", 0.2, 0.8, 0.0, 1e-8, 10, 8, 2),
    ]
    json.dump({"generator": "scripts/gp_reference.py", "gp_cases": cases, "normal": normal_tails()},
              sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
