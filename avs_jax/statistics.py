"""The statistics of ``avs-jax report``, in float64 numpy: descriptive summaries, seeded
percentile bootstrap intervals (plain and paired), and two paired tests against zero, the
Wilcoxon signed-rank test (normal approximation with the tie correction, zeros dropped) and
a sign-flip permutation test (exact for few pairs, seeded Monte Carlo otherwise), an exact
McNemar test of paired yes/no outcomes, and a two-sample permutation test of a difference of
means (seeded Monte Carlo)."""

from __future__ import annotations

import math
import zlib

import numpy as np

LEVEL = 0.95
"""Coverage of the bootstrap intervals."""

EXACT_SIGN_FLIPS = 12
"""Up to this many pairs the sign-flip test enumerates all 2^n sign patterns."""


def rng_for(seed: int, *labels: str) -> np.random.Generator:
    """A generator for one statistic, seeded by ``seed`` and the statistic's labels, so that
    each interval is reproducible whatever else the report computes."""
    words = [seed] + [zlib.crc32(label.encode()) for label in labels]
    return np.random.default_rng(np.random.SeedSequence(words))


def describe(values: np.ndarray) -> dict:
    """n, mean, population std and median of a 1-D float64 array (NaN when empty)."""
    x = np.asarray(values, np.float64)
    if x.size == 0:
        return {"n": 0, "mean": math.nan, "std": math.nan, "median": math.nan}
    return {
        "n": int(x.size),
        "mean": float(np.mean(x)),
        "std": float(np.std(x)),
        "median": float(np.median(x)),
    }


def percentile_interval(samples: np.ndarray, level: float = LEVEL) -> tuple[float, float]:
    """The central ``level`` percentile interval of bootstrap samples (shape (B,), float64);
    NaN when any sample is not finite."""
    s = np.asarray(samples, np.float64)
    if s.size == 0 or not np.all(np.isfinite(s)):
        return (math.nan, math.nan)
    tail = 100.0 * (1.0 - level) / 2.0
    lo, hi = np.percentile(s, [tail, 100.0 - tail])
    return (float(lo), float(hi))


def bootstrap_indices(n: int, rng: np.random.Generator, n_boot: int) -> np.ndarray:
    """Resampling indices with replacement, shape (n_boot, n), int64."""
    return rng.integers(0, n, size=(n_boot, n))


def bootstrap_means(values: np.ndarray, rng: np.random.Generator, n_boot: int) -> np.ndarray:
    """Means of ``n_boot`` resamples of a 1-D array: shape (n_boot,), float64."""
    x = np.asarray(values, np.float64)
    if x.size == 0:
        return np.full(0, math.nan)
    return x[bootstrap_indices(x.size, rng, n_boot)].mean(axis=1)


def improvement(method_mean: np.ndarray | float, base_mean: np.ndarray | float) -> np.ndarray:
    """``100 (1 - method / base)`` elementwise in float64; NaN where ``base`` is 0."""
    m = np.asarray(method_mean, np.float64)
    b = np.asarray(base_mean, np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        out = 100.0 * (1.0 - m / b)
    return np.where(b == 0.0, math.nan, out)


def paired_bootstrap(
    method: np.ndarray, base: np.ndarray, rng: np.random.Generator, n_boot: int
) -> tuple[np.ndarray, np.ndarray]:
    """Improvements and mean differences over resampled configurations.

    Args:
      method, base: paired values, float64, shape (pairs, q); row i of both is one
        configuration, and every resample takes the same rows of both.

    Returns:
      (improvements, differences): float64, shape (n_boot, q) each.
    """
    idx = bootstrap_indices(method.shape[0], rng, n_boot)
    m = method[idx].mean(axis=1)
    b = base[idx].mean(axis=1)
    return improvement(m, b), m - b


def average_ranks(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """1-based ranks with ties given their average rank, and the sizes of the tie groups.

    Returns:
      (ranks float64 of the shape of ``values``, tie-group sizes int64 (groups,)).
    """
    x = np.asarray(values, np.float64)
    _, inverse, counts = np.unique(x, return_inverse=True, return_counts=True)
    first = np.cumsum(counts) - counts  # 0-based position of each group's first member
    mean_rank = first + (counts + 1) / 2.0
    return mean_rank[inverse].astype(np.float64), counts.astype(np.int64)


def wilcoxon_signed_rank(differences: np.ndarray) -> dict:
    """Two-sided Wilcoxon signed-rank test of paired differences (1-D) against 0.

    Zero differences are dropped; |d| is ranked with average ranks for ties; W+ is the rank
    sum of the positive differences. With n nonzero differences and tie groups of sizes t,
    ``z = (W+ - n(n+1)/4) / sqrt(n(n+1)(2n+1)/24 - sum(t^3 - t)/48)`` and
    ``p = erfc(|z| / sqrt 2)`` (normal approximation, no continuity correction).
    p is NaN when every difference is 0.
    """
    d = np.asarray(differences, np.float64)
    d = d[d != 0.0]
    n = int(d.size)
    if n == 0:
        return {"n": 0, "w_plus": math.nan, "z": math.nan, "p": math.nan}
    ranks, ties = average_ranks(np.abs(d))
    w_plus = float(np.sum(ranks[d > 0]))
    mean = n * (n + 1) / 4.0
    var = n * (n + 1) * (2 * n + 1) / 24.0 - float(np.sum(ties**3 - ties)) / 48.0
    z = (w_plus - mean) / math.sqrt(var)
    return {"n": n, "w_plus": w_plus, "z": z, "p": math.erfc(abs(z) / math.sqrt(2.0))}


def sign_flip_p(
    differences: np.ndarray,
    rng: np.random.Generator,
    n_perm: int = 10_000,
    exact_max: int = EXACT_SIGN_FLIPS,
) -> tuple[float, bool]:
    """Two-sided sign-flip permutation p-value of the mean of paired differences (1-D).

    The statistic is |sum(d)|. Up to ``exact_max`` pairs every one of the 2^n sign patterns
    is scored and p is the fraction at least as extreme (exact); beyond, ``n_perm`` random
    patterns give ``(1 + count) / (1 + n_perm)``.

    Returns:
      (p, exact). p is NaN without pairs.
    """
    d = np.asarray(differences, np.float64)
    n = d.size
    if n == 0:
        return math.nan, True
    observed = abs(float(np.sum(d)))
    tol = 1e-9 * max(1.0, float(np.sum(np.abs(d))))
    if n <= exact_max:
        bits = (np.arange(2**n)[:, None] >> np.arange(n)[None, :]) & 1
        stats = np.abs((1 - 2 * bits).astype(np.float64) @ d)
        return float(np.mean(stats >= observed - tol)), True
    count = 0
    for start in range(0, n_perm, 1000):
        k = min(1000, n_perm - start)
        signs = rng.choice(np.array([-1.0, 1.0]), size=(k, n))
        count += int(np.sum(np.abs(signs @ d) >= observed - tol))
    return (1 + count) / (1 + n_perm), False


def mcnemar_exact_p(only_a: int, only_b: int) -> float:
    """Two-sided exact McNemar p-value of paired yes/no outcomes (e.g. target found).

    ``only_a`` pairs have the outcome in A alone, ``only_b`` in B alone; concordant pairs carry
    no information. Under the null each of the ``n = only_a + only_b`` discordant pairs falls
    either way with probability 1/2, so ``p = min(1, 2 P(X <= min(only_a, only_b)))`` for
    ``X ~ Binomial(n, 1/2)``, summed exactly in integers. 1.0 without discordant pairs.
    """
    if only_a < 0 or only_b < 0:
        raise ValueError(f"discordant counts must be >= 0, got {only_a} and {only_b}")
    n = only_a + only_b
    tail = sum(math.comb(n, k) for k in range(min(only_a, only_b) + 1))
    return min(1.0, 2 * tail / 2**n)


def two_sample_permutation_p(
    x: np.ndarray, y: np.ndarray, rng: np.random.Generator, n_perm: int = 10_000
) -> float:
    """Two-sided permutation p-value of ``mean(x) - mean(y)`` for two independent samples.

    Under the null the values of both (1-D, float64) are exchangeable: each of ``n_perm``
    draws deals the pooled values at random into groups of the sizes of ``x`` and ``y``, and
    p = ``(1 + count) / (1 + n_perm)``, count being the draws whose |difference of means| is at
    least the observed one. NaN when either sample is empty.
    """
    a = np.asarray(x, np.float64)
    b = np.asarray(y, np.float64)
    if a.size == 0 or b.size == 0:
        return math.nan
    pooled = np.concatenate([a, b])
    observed = abs(float(a.mean() - b.mean()))
    tol = 1e-9 * max(1.0, float(np.abs(pooled).max()))
    batch = max(1, min(1000, 4_000_000 // pooled.size))  # draws a batch, memory bounded
    count = 0
    for start in range(0, n_perm, batch):
        k = min(batch, n_perm - start)
        dealt = np.argsort(rng.random((k, pooled.size)), axis=1)
        drawn = pooled[dealt]
        diffs = drawn[:, : a.size].mean(axis=1) - drawn[:, a.size :].mean(axis=1)
        count += int(np.sum(np.abs(diffs) >= observed - tol))
    return (1 + count) / (1 + n_perm)


# ----------------------------------------------------------------------------- the report
