"""Chi-square and binomial quantiles for the consistency criteria (standard library only: no scipy on the
bench). chi2_cdf is the regularised lower incomplete gamma P(k/2, x/2) (series below a + 1, Lentz continued
fraction above, Numerical Recipes 6.2); chi2_ppf inverts it by bisection to 1e-12 relative; binom_cdf sums
the terms in log space."""
import math


def _gamma_p(a, x):
    """Regularised lower incomplete gamma P(a, x), a > 0, x >= 0."""
    if x <= 0.0:
        return 0.0
    lg = a * math.log(x) - x - math.lgamma(a)
    if x < a + 1.0:  # series
        term = total = 1.0 / a
        ap = a
        for _ in range(100000):
            ap += 1.0
            term *= x / ap
            total += term
            if abs(term) < abs(total) * 1e-16:
                break
        return total * math.exp(lg)
    tiny = 1e-300  # continued fraction for Q = 1 - P (modified Lentz)
    b = x + 1.0 - a
    c = 1.0 / tiny
    d = 1.0 / b
    h = d
    for i in range(1, 100000):
        an = -i * (i - a)
        b += 2.0
        d = an * d + b
        d = tiny if abs(d) < tiny else d
        c = b + an / c
        c = tiny if abs(c) < tiny else c
        d = 1.0 / d
        delta = d * c
        h *= delta
        if abs(delta - 1.0) < 1e-16:
            break
    return 1.0 - math.exp(lg) * h


def chi2_cdf(x, k):
    """P(X <= x) for X ~ chi-square with k (> 0) degrees of freedom."""
    return _gamma_p(0.5 * k, 0.5 * x)


def chi2_ppf(p, k):
    """The p-quantile (0 < p < 1) of the chi-square distribution with k degrees of freedom."""
    if not 0.0 < p < 1.0 or not k > 0:
        raise ValueError(f"chi2_ppf: p {p} outside (0, 1) or k {k} <= 0")
    lo, hi = 0.0, max(1.0, k)
    while chi2_cdf(hi, k) < p:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if chi2_cdf(mid, k) < p:
            lo = mid
        else:
            hi = mid
        if hi - lo <= 1e-12 * hi:
            break
    return 0.5 * (lo + hi)


def nees_interval(n_samples, dof, p=0.95):
    """Two-sided p interval of the mean of n_samples independent chi-square(dof)/dof variables: the sum is
    chi-square(n dof), so the mean lies in [ppf((1 - p)/2, n dof), ppf((1 + p)/2, n dof)] / (n dof)."""
    k = n_samples * dof
    return chi2_ppf(0.5 * (1.0 - p), k) / k, chi2_ppf(0.5 * (1.0 + p), k) / k


def binom_cdf(k, n, p):
    """P(X <= k) for X ~ binomial(n, p)."""
    if k < 0:
        return 0.0
    if k >= n:
        return 1.0
    lp, lq = math.log(p), math.log1p(-p)
    terms = [math.lgamma(n + 1) - math.lgamma(i + 1) - math.lgamma(n - i + 1) + i * lp + (n - i) * lq
             for i in range(int(k) + 1)]
    m = max(terms)
    return min(1.0, math.exp(m) * sum(math.exp(x - m) for x in terms))
