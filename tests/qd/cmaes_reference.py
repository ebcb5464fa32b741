"""Our CMA-ES (src/qd/cma_es.cpp) against python3-cmaes, an independent implementation of Hansen's
tutorial: the default parameters must agree exactly, and the evaluations to 1e-8 on the sphere, the
ellipsoid and Rosenbrock (n = 10, same x0, sigma0 and lambda) must not differ statistically.
Exits 77 (CTest's SKIP_RETURN_CODE) without python3-cmaes: `apt-get install python3-cmaes`."""
import json
import subprocess
import sys

try:
    import numpy as np
    from cmaes import CMA
    from scipy.stats import mannwhitneyu
except ImportError as e:
    print(f"SKIP: {e} (apt-get install python3-cmaes)")
    sys.exit(77)

HELPER = sys.argv[1]
SEEDS = 25


def ours(*args):
    return json.loads(subprocess.run([HELPER, *map(str, args)], check=True, capture_output=True,
                                     text=True).stdout)


def compare_parameters():
    for n in (2, 3, 5, 10, 40, 100):
        for lam in (None, 10, 36, 101):
            ref = CMA(mean=np.zeros(n), sigma=0.5, population_size=lam)
            p = ours("parameters", n, ref.population_size)
            pairs = {"mu": ref._mu, "mu_eff": ref._mu_eff, "c_sigma": ref._c_sigma,
                     "d_sigma": ref._d_sigma, "c_c": ref._cc, "c_1": ref._c1, "c_mu": ref._cmu,
                     "chi_n": ref._chi_n}
            for key, want in pairs.items():
                # python3-cmaes takes min(1 - c_1 - 1e-8, ...) for c_mu where the tutorial has
                # min(1 - c_1, ...): they differ only when 1 - c_1 is the minimum (lambda >> n).
                tol = 2e-8 if key == "c_mu" else 1e-13
                assert abs(p[key] - want) <= tol * max(1.0, abs(want)), (n, lam, key, p[key], want)
            # Where c_mu = 1 - c_1, the tutorial's alpha_posdef (eq. 52) is 0 and python3-cmaes's
            # 1e-8 / (n c_mu): the negative weights are 0 against ~1e-10. Elsewhere: equal.
            capped = p["c_mu"] == 1 - p["c_1"]
            np.testing.assert_allclose(p["weights"], ref._weights, rtol=1e-13,
                                       atol=1e-8 if capped else 1e-15)
    print("parameters: equal for n in 2..100 and lambda in default, 10, 36, 101")


def reference_run(function, n, seed):
    f = {"sphere": lambda x: float(x @ x),
         "ellipsoid": lambda x: float(np.sum(1e6 ** (np.arange(n) / (n - 1)) * x * x)),
         "rosenbrock": lambda x: float(np.sum(100 * (x[1:] - x[:-1] ** 2) ** 2 + (1 - x[:-1]) ** 2))}[function]
    x0 = np.zeros(n) if function == "rosenbrock" else np.ones(n)
    es = CMA(mean=x0, sigma=0.5, seed=seed)
    evaluations = 0
    while evaluations < 100000 and not es.should_stop():
        told = []
        for _ in range(es.population_size):
            x = es.ask()
            value = f(x)
            evaluations += 1
            if value < 1e-8:
                return evaluations, True
            told.append((x, value))
        es.tell(told)
    return evaluations, False


def compare_speed():
    failures = []
    for function in ("sphere", "ellipsoid", "rosenbrock"):
        mine = ours("run", function, 10, SEEDS)
        theirs = [reference_run(function, 10, seed) for seed in range(1, SEEDS + 1)]
        a = [r["evaluations"] for r in mine if r["reached"]]
        b = [e for e, reached in theirs if reached]
        p = mannwhitneyu(a, b).pvalue
        print(f"{function}: ours median {np.median(a):.0f} evaluations ({len(a)}/{SEEDS} reached), "
              f"python3-cmaes {np.median(b):.0f} ({len(b)}/{SEEDS}); Mann-Whitney p = {p:.3f}")
        if p < 0.01 or abs(len(a) - len(b)) > SEEDS // 5:
            failures.append(function)
    assert not failures, f"convergence speed differs on {failures}"


compare_parameters()
compare_speed()
print("PASS")
