"""Exact binomial confidence bounds for rates measured in trials (ROS-free).

Every rate the project reports (trials, detector precision and recall, planning success) is a
count k of n independent trials. The Clopper-Pearson interval inverts two one-sided binomial
tests, so it covers the true rate with at least the stated probability for every n, also at
k = 0 or k = n, where the normal approximation gives an empty or absurd interval.
"""
from __future__ import annotations


def _check(k: int, n: int, level: float) -> None:
    if not 0.0 < level < 1.0:
        raise ValueError(f'confidence level must lie in (0, 1), got {level}')
    if n < 0 or not 0 <= k <= n:
        raise ValueError(f'a rate needs 0 <= k <= n, got k {k} of n {n}')


def clopper_pearson(k: int, n: int, level: float = 0.95) -> tuple[float, float] | None:
    """Return the exact two-sided `level` interval (lo, hi) of a rate of `k` in `n` trials, or
    None when `n` is 0."""
    _check(k, n, level)
    if n == 0:
        return None
    from scipy.stats import beta

    a = (1.0 - level) / 2.0
    lo = 0.0 if k == 0 else float(beta.ppf(a, k, n - k + 1))
    hi = 1.0 if k == n else float(beta.ppf(1.0 - a, k + 1, n - k))
    return lo, hi


def upper_bound(k: int, n: int, level: float = 0.95) -> float | None:
    """Return the exact one-sided `level` upper bound of a rate of `k` in `n` trials (e.g. of
    failures: 0 in 200 gives 0.0149), or None when `n` is 0."""
    _check(k, n, level)
    if n == 0:
        return None
    if k == n:
        return 1.0
    from scipy.stats import beta

    return float(beta.ppf(level, k + 1, n - k))
