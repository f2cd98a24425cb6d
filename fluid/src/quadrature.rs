//! Gauss-Legendre rules on [0, 1], computed by Newton iteration on the Legendre polynomials.

/// A Gauss-Legendre rule mapped to [0, 1].
#[derive(Debug, Clone)]
pub struct GaussLegendre {
    /// Abscissae in (0, 1), ascending.
    pub x: Vec<f64>,
    /// Weights, summing to 1.
    pub w: Vec<f64>,
}

impl GaussLegendre {
    /// The `n`-point rule (`n >= 1`), exact for polynomials of degree `2n - 1`.
    pub fn new(n: usize) -> Self {
        assert!(n >= 1);
        let mut x = vec![0.0; n];
        let mut w = vec![0.0; n];
        for i in 0..n.div_ceil(2) {
            // Tricomi initial guess, then Newton.
            let mut t = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (p, d) = legendre(n, t);
                dp = d;
                let dt = p / d;
                t -= dt;
                if dt.abs() < 1e-16 {
                    break;
                }
            }
            let (_, d) = legendre(n, t);
            if d != 0.0 {
                dp = d;
            }
            let wt = 2.0 / ((1.0 - t * t) * dp * dp);
            // map [-1, 1] -> [0, 1]
            x[i] = 0.5 * (1.0 - t);
            x[n - 1 - i] = 0.5 * (1.0 + t);
            w[i] = 0.5 * wt;
            w[n - 1 - i] = 0.5 * wt;
        }
        if n % 2 == 1 {
            x[n / 2] = 0.5;
        }
        GaussLegendre { x, w }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Always false (a rule has at least one point).
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }
}

/// `(P_n(t), P_n'(t))` by the three-term recurrence.
fn legendre(n: usize, t: f64) -> (f64, f64) {
    let mut p0 = 1.0;
    let mut p1 = t;
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let p2 = ((2 * k - 1) as f64 * t * p1 - (k - 1) as f64 * p0) / k as f64;
        p0 = p1;
        p1 = p2;
    }
    let d = n as f64 * (t * p1 - p0) / (t * t - 1.0);
    (p1, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_polynomials() {
        for n in [1usize, 2, 5, 8, 10, 16] {
            let g = GaussLegendre::new(n);
            let ws: f64 = g.w.iter().sum();
            assert!((ws - 1.0).abs() < 1e-14);
            for deg in 0..(2 * n) {
                let q: f64 =
                    g.x.iter()
                        .zip(&g.w)
                        .map(|(x, w)| w * x.powi(deg as i32))
                        .sum();
                let exact = 1.0 / (deg as f64 + 1.0);
                assert!((q - exact).abs() < 1e-14, "n {n} deg {deg}: {q} vs {exact}");
            }
        }
    }
}
