"""The exact binomial bounds against values computed independently."""
import math

import pytest

from hrrt.stats import clopper_pearson, upper_bound


@pytest.mark.parametrize('k, n, expected', [
    (0, 10, (0.0, 0.3085)),   # 1 - 0.025 ** (1 / 10)
    (10, 10, (0.6915, 1.0)),
    (5, 10, (0.1871, 0.8129)),
    (297, 300, (0.9710, 0.9979)),
    (0, 200, (0.0, 0.0183)),  # 1 - 0.025 ** (1 / 200)
])
def test_the_two_sided_interval_has_the_published_values(k, n, expected):
    assert clopper_pearson(k, n) == pytest.approx(expected, abs=1e-4)


@pytest.mark.parametrize('n', [10, 200, 1000])
def test_no_failure_in_n_has_the_closed_form_bound(n):
    # P(0 failures | p) = (1 - p) ** n = 0.05 at the bound
    assert upper_bound(0, n) == pytest.approx(1 - 0.05 ** (1 / n), rel=1e-9)
    lo, hi = clopper_pearson(0, n)
    assert lo == 0.0 and hi == pytest.approx(1 - 0.025 ** (1 / n), rel=1e-9)


def test_zero_failures_in_200_is_at_most_one_and_a_half_percent():
    assert round(100 * upper_bound(0, 200), 2) == 1.49


@pytest.mark.parametrize('k, n', [(1, 20), (3, 200), (17, 40)])
def test_the_bounds_are_where_the_binomial_tail_is_the_level(k, n):
    # the upper bound p makes k or fewer events exactly 5 % likely (2.5 % for the interval)
    def at_most_k(p):
        return sum(math.comb(n, i) * p ** i * (1 - p) ** (n - i) for i in range(k + 1))

    def at_least_k(p):
        return 1 - at_most_k(p) + math.comb(n, k) * p ** k * (1 - p) ** (n - k)
    assert at_most_k(upper_bound(k, n)) == pytest.approx(0.05, abs=1e-9)
    lo, hi = clopper_pearson(k, n)
    assert at_most_k(hi) == pytest.approx(0.025, abs=1e-9)
    assert at_least_k(lo) == pytest.approx(0.025, abs=1e-9)


def test_all_successes_and_no_trials():
    assert upper_bound(5, 5) == 1.0 and clopper_pearson(5, 5)[1] == 1.0
    assert clopper_pearson(0, 0) is None and upper_bound(0, 0) is None


@pytest.mark.parametrize('k, n, level', [(3, 2, 0.95), (-1, 5, 0.95), (1, 5, 1.0), (1, 5, 0)])
def test_impossible_counts_are_refused(k, n, level):
    with pytest.raises(ValueError):
        clopper_pearson(k, n, level)
    with pytest.raises(ValueError):
        upper_bound(k, n, level)


@pytest.mark.parametrize('k, n', [(0, 200), (1, 7), (12, 50), (199, 200)])
def test_the_interval_is_scipys_exact_binomial_interval(k, n):
    from scipy.stats import binomtest

    exact = binomtest(k, n).proportion_ci(0.95, method='exact')
    assert clopper_pearson(k, n) == pytest.approx((exact.low, exact.high), abs=1e-12)
    one_sided = binomtest(k, n, alternative='less').proportion_ci(0.95, method='exact')
    assert upper_bound(k, n) == pytest.approx(one_sided.high, abs=1e-12)
