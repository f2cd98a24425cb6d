"""Gauss rules for the weight ln(1/x) on [0, 1], for crates/fluid/src/quadrature.rs (GAUSS_LOG_8, GAUSS_LOG_12).

int_0^1 f(x) ln(1/x) dx ~ sum_k w_k f(x_k), exact for polynomials of degree 2n - 1.
Method: the ordinary moments mu_k = 1/(k+1)^2 in 120-digit arithmetic, the Chebyshev algorithm
for the three-term recurrence (the ill-conditioning of ordinary moments is absorbed by the
precision), Golub-Welsch (eigenpairs of the Jacobi matrix) for nodes and weights.
Run: python3 scripts/reference/gauss_log.py  (needs mpmath)
"""
import mpmath as mp

mp.mp.dps = 120


def recurrence(n):
    mu = [mp.mpf(1) / (k + 1) ** 2 for k in range(2 * n)]
    # Chebyshev algorithm (Gautschi, Orthogonal Polynomials, Alg. 2.1)
    alpha, beta = [mp.mpf(0)] * n, [mp.mpf(0)] * n
    sig_prev = [mp.mpf(0)] * (2 * n)
    sig = mu[:]
    alpha[0] = mu[1] / mu[0]
    beta[0] = mu[0]
    for k in range(1, n):
        new = [mp.mpf(0)] * (2 * n)
        for l in range(k, 2 * n - k):
            new[l] = sig[l + 1] - alpha[k - 1] * sig[l] - beta[k - 1] * sig_prev[l]
        alpha[k] = new[k + 1] / new[k] - sig[k] / sig[k - 1]
        beta[k] = new[k] / sig[k - 1]
        sig_prev, sig = sig, new
    return alpha, beta


def rule(n):
    alpha, beta = recurrence(n)
    j = mp.matrix(n, n)
    for i in range(n):
        j[i, i] = alpha[i]
        if i + 1 < n:
            j[i, i + 1] = j[i + 1, i] = mp.sqrt(beta[i + 1])
    e, q = mp.eigsy(j)
    pts = sorted((e[i], beta[0] * q[0, i] ** 2) for i in range(n))
    return pts


if __name__ == "__main__":
    for n in (8, 12):
        pts = rule(n)
        # self-check: exact for x^k, k < 2n
        for k in range(2 * n):
            s = sum(w * x**k for x, w in pts)
            assert abs(s - mp.mpf(1) / (k + 1) ** 2) < mp.mpf(10) ** -90, (n, k)
        print(f"// {n}-point rule for the weight ln(1/x) on [0, 1]: (x, w), nearest doubles")
        for x, w in pts:
            print(f"    ({float(x)!r}, {float(w)!r}),")
