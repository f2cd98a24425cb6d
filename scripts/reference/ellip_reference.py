"""Reference values of the complete elliptic integrals for crates/fluid/src/elliptic/tests.rs (REFERENCE).

Each row: the complementary parameter m1 = 1 - m (a double), then K(1 - m1) and E(1 - m1) each as
a double-double (hi, lo: hi the nearest double, lo the nearest double to the remainder), computed
by mpmath at 60 digits from the exact value of that double, so a test can measure errors below
half an ulp. Run: python3 scripts/reference/ellip_reference.py  (needs mpmath)
"""
import mpmath as mp

mp.mp.dps = 60

m1s = [10.0 ** (-k / 2) for k in range(1, 33)]
m1s += [1.0 - j / 40 for j in range(1, 40)]
m1s += [1.0 - 10.0 ** (-k) for k in range(2, 11)]


def dd(v):
    hi = float(v)
    return hi, float(v - mp.mpf(hi))


for m1 in sorted(set(m1s)):
    m = 1 - mp.mpf(m1)
    kh, kl = dd(mp.ellipk(m))
    eh, el = dd(mp.ellipe(m))
    print(f"        ({m1!r}, {kh!r}, {kl!r}, {eh!r}, {el!r}),")
