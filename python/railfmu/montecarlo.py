"""Monte Carlo statistics of a study: per value of one axis (the speed), the
distribution of each metric over the samples (the other axes: irregularity seeds,
random parameters), its mean, standard deviation and the 99.85 % quantile.

99.85 % is the quantile that EN 14363 (acceptance of running characteristics,
on-track tests and simulations) takes as the statistical value of an assessment
quantity, the one-sided 3σ point of a normal distribution. Two estimates are given:

- the empirical quantile (numpy's linear interpolation between order statistics,
  Hyndman and Fan type 7) with the distribution-free confidence interval from the
  order statistics: P(X(r) ≤ ξp < X(s)) = Σ_{k=r}^{s−1} C(n,k) p^k (1−p)^(n−k)
  (David and Nagaraja, *Order Statistics*, 3rd ed., Section 7.1). Its upper end
  needs n ≥ ln(α/2)/ln(p) samples (2 458 at 95 %): with fewer it is NaN, an honest
  "not known from these samples";
- the normal estimate x̄ + z_p s (z_0.9985 = 2.9677) with a bootstrap percentile
  interval (2 000 resamples, seeded, so the table is reproducible).

    [analysis.monte_carlo]
    by = "speed"                     # the axis the statistics are grouped by
    metrics = ["YQ", "sumY"]         # default: every metric
    quantile = 0.9985
    confidence = 0.95
"""

from __future__ import annotations

import csv
import math
import pathlib
from statistics import NormalDist

import numpy as np


def binomial_cdf(n: int, p: float) -> np.ndarray:
    """P(B ≤ k) for k = 0..n, B ~ Binomial(n, p), from the pmf in log space."""
    k = np.arange(n + 1)
    lg = np.array([math.lgamma(j + 1) for j in range(n + 1)])
    log_pmf = lg[n] - lg - lg[::-1] + k * math.log(p) + (n - k) * math.log1p(-p)
    return np.minimum(np.cumsum(np.exp(log_pmf - log_pmf.max())) * math.exp(log_pmf.max()), 1.0)


def order_statistic_interval(x, p: float, confidence: float):
    """Distribution-free interval [X(r), X(s)] of the p-quantile, coverage ≥
    confidence with α/2 on each side; an end that needs more samples is NaN."""
    x = np.sort(np.asarray(x, dtype=float))
    n, a = len(x), 0.5 * (1 - confidence)
    cdf = binomial_cdf(n, p)  # cdf[k] = P(B ≤ k)
    # r: the largest with P(B ≤ r−1) ≤ α/2; s: the smallest with P(B ≤ s−1) ≥ 1 − α/2.
    r = int(np.count_nonzero(cdf[:n] <= a))
    s = int(np.argmax(cdf >= 1 - a)) + 1 if (cdf[:n] >= 1 - a).any() else n + 1
    lo = x[r - 1] if r >= 1 else math.nan
    hi = x[s - 1] if s <= n else math.nan
    return lo, hi


def normal_quantile(x, p: float, confidence: float, resamples: int = 2000, seed: int = 0):
    """x̄ + z_p s with its bootstrap percentile interval."""
    x = np.asarray(x, dtype=float)
    z = NormalDist().inv_cdf(p)
    est = float(np.mean(x) + z * np.std(x, ddof=1)) if len(x) > 1 else math.nan
    if len(x) < 3:
        return est, math.nan, math.nan
    rng = np.random.default_rng(seed)
    b = x[rng.integers(0, len(x), size=(resamples, len(x)))]
    boot = b.mean(axis=1) + z * b.std(axis=1, ddof=1)
    a = 0.5 * (1 - confidence)
    return est, float(np.quantile(boot, a)), float(np.quantile(boot, 1 - a))


def statistics(x, p=0.9985, confidence=0.95) -> dict:
    x = np.asarray([v for v in x if math.isfinite(v)], dtype=float)
    if not len(x):
        return {"n": 0}
    lo, hi = order_statistic_interval(x, p, confidence)
    qn, qn_lo, qn_hi = normal_quantile(x, p, confidence)
    return {"n": len(x), "mean": float(np.mean(x)), "std": float(np.std(x, ddof=1)) if len(x) > 1 else math.nan,
            "max": float(np.max(x)), "quantile": float(np.quantile(x, p)), "quantile_lo": lo, "quantile_hi": hi,
            "normal_quantile": qn, "normal_quantile_lo": qn_lo, "normal_quantile_hi": qn_hi}


FIELDS = ["n", "mean", "std", "max", "quantile", "quantile_lo", "quantile_hi", "normal_quantile",
          "normal_quantile_lo", "normal_quantile_hi"]


def analyse(table, spec: dict, metric_names: list[str], out: pathlib.Path) -> list[dict]:
    rows = [r for r in table.to_pylist() if r["status"] == "ok"]
    by = spec.get("by", "speed")
    p, conf = float(spec.get("quantile", 0.9985)), float(spec.get("confidence", 0.95))
    metrics = spec.get("metrics", metric_names)
    levels = sorted({r[by] for r in rows})
    results = []
    for m in metrics:
        for level in levels:
            x = [r[m] for r in rows if r[by] == level]
            results.append({"metric": m, by: level} | statistics(x, p, conf))
    with open(out / "montecarlo.csv", "w", newline="") as f:
        w = csv.DictWriter(f, ["metric", by] + FIELDS, restval="")
        w.writeheader()
        w.writerows(results)
    for m in metrics:
        _plot(rows, [r for r in results if r["metric"] == m], m, by, p, out / f"montecarlo_{_file(m)}.png")
    return results


def _file(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_" else "_" for c in name)


def _plot(rows, stats, metric, by, p, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    levels = [s[by] for s in stats]
    data = [[r[metric] for r in rows if r[by] == lv] for lv in levels]
    pos = np.arange(len(levels))
    ax.boxplot(data, positions=pos, widths=0.5)
    rng = np.random.default_rng(0)
    for i, d in enumerate(data):
        ax.plot(i + rng.uniform(-0.15, 0.15, len(d)), d, ".", color="C0", alpha=0.5)
    ax.plot(pos, [s.get("mean", math.nan) for s in stats], "s-", color="C1", label="mean")
    q = np.array([s.get("quantile", math.nan) for s in stats])
    lo = np.array([s.get("quantile_lo", math.nan) for s in stats])
    hi = np.array([s.get("quantile_hi", math.nan) for s in stats])
    ax.plot(pos, q, "^-", color="C3", label=f"{100 * p:g} % quantile (empirical)")
    known = np.isfinite(lo) & np.isfinite(hi)
    if known.any():
        ax.errorbar(pos[known], q[known], yerr=[q[known] - lo[known], hi[known] - q[known]], fmt="none", ecolor="C3",
                    capsize=4, label="order-statistics interval")
    qn = np.array([s.get("normal_quantile", math.nan) for s in stats])
    qlo = np.array([s.get("normal_quantile_lo", math.nan) for s in stats])
    qhi = np.array([s.get("normal_quantile_hi", math.nan) for s in stats])
    ax.errorbar(pos + 0.2, qn, yerr=[qn - qlo, qhi - qn], fmt="v", color="C2", capsize=4,
                label="mean + z·s, bootstrap interval")
    ax.set_xticks(pos, [f"{lv:g}" if isinstance(lv, float) else str(lv) for lv in levels])
    ax.set_xlabel(by)
    ax.set_ylabel(metric)
    ax.set_title(f"{metric}: distribution over the samples")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
