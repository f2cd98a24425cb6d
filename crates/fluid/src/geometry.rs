//! Bubble surface geometry in the meridian plane: nodes ordered from the north pole (on the
//! axis) to the south pole (on the axis). Normal convention: `n = (dz/ds, -dr/ds)` for the
//! node order, which points out of the fluid (into the bubble, into a sphere, down into a wall).

/// The radius of the sphere of volume `v`, `(3 v / (4 pi))^(1/3)`.
pub fn equivalent_radius(v: f64) -> f64 {
    (3.0 * v / (4.0 * std::f64::consts::PI)).cbrt()
}

/// Volume `pi int r^2 dz` of the body of revolution bounded by straight panels (exact for the
/// polygon), nodes north to south.
pub fn volume(r: &[f64], z: &[f64]) -> f64 {
    let mut v = 0.0;
    for k in 0..r.len() - 1 {
        let (r1, r2) = (r[k], r[k + 1]);
        v -= (z[k + 1] - z[k]) * (r1 * r1 + r1 * r2 + r2 * r2) / 3.0;
    }
    std::f64::consts::PI * v
}

/// Axial centroid of the polygonal body of revolution: `int pi r^2 z dz / V`.
pub fn centroid_z(r: &[f64], z: &[f64]) -> f64 {
    // r^2 z is cubic along a panel: two-point Gauss is exact.
    let g = 0.5 / 3f64.sqrt();
    let mut m = 0.0;
    for k in 0..r.len() - 1 {
        let dz = z[k + 1] - z[k];
        for t in [0.5 - g, 0.5 + g] {
            let rr = r[k] + t * (r[k + 1] - r[k]);
            let zz = z[k] + t * dz;
            m -= 0.5 * dz * rr * rr * zz;
        }
    }
    std::f64::consts::PI * m / volume(r, z)
}

/// How the bubble surface is represented between its nodes (the structure and wall panels are
/// always straight).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Surface {
    /// Straight panels, `phi` and `dphi/dn` linear on each (report Eq. 16).
    #[default]
    Linear,
    /// Cubic splines through the nodes in the chord arc length for the position, `phi` and
    /// `dphi/dn`, with the poles' parities (`kernel::spline`; docs/PERFORMANCE.md
    /// "Higher-order surfaces").
    Spline,
}

/// The volume of the surface `(r, z)` as `surface` represents it: the polygon's for straight
/// panels, [`volume_cubic`] for splines (the polygon's `O(h^2)` error would otherwise be the
/// largest error of a gas bubble's pressure and of `R_min`).
pub fn volume_on(surface: Surface, r: &[f64], z: &[f64]) -> f64 {
    match surface {
        Surface::Linear => volume(r, z),
        Surface::Spline => volume_cubic(r, z).0,
    }
}

/// The axial centroid as `surface` represents the surface (see [`volume_on`]).
pub fn centroid_z_on(surface: Surface, r: &[f64], z: &[f64]) -> f64 {
    match surface {
        Surface::Linear => centroid_z(r, z),
        Surface::Spline => {
            let (v, m) = volume_cubic(r, z);
            m / v
        }
    }
}

/// The 6-point Gauss-Legendre rule on [0, 1] as `(x, w)` (a table: the volume is computed in
/// the step loop, which does not allocate).
const GAUSS6: [(f64, f64); 6] = {
    const X: [f64; 3] = [
        0.238_619_186_083_196_9,
        0.661_209_386_466_264_5,
        0.932_469_514_203_152,
    ];
    const W: [f64; 3] = [
        0.467_913_934_572_691,
        0.360_761_573_048_138_6,
        0.171_324_492_379_170_4,
    ];
    [
        (0.5 * (1.0 - X[2]), 0.5 * W[2]),
        (0.5 * (1.0 - X[1]), 0.5 * W[1]),
        (0.5 * (1.0 - X[0]), 0.5 * W[0]),
        (0.5 * (1.0 + X[0]), 0.5 * W[0]),
        (0.5 * (1.0 + X[1]), 0.5 * W[1]),
        (0.5 * (1.0 + X[2]), 0.5 * W[2]),
    ]
};

/// `(V, int pi r^2 z dz)` of the body bounded by the local cubics: on each panel the cubic in
/// chord arc length through the node before, its two nodes and the node after (mirror nodes
/// through the axis at the poles: `r` odd, `z` even), integrated by the 6-point Gauss rule
/// (exact: `r^2 z z'` has degree 11). `O(h^4)` like the spline, without its workspace.
pub fn volume_cubic(r: &[f64], z: &[f64]) -> (f64, f64) {
    let n = r.len() - 1;
    if n < 2 {
        return (volume(r, z), volume(r, z) * z[0]);
    }
    let chord = |k: usize| (r[k + 1] - r[k]).hypot(z[k + 1] - z[k]);
    // node k of the stencil, with the mirror nodes -1 and n + 1
    let node = |k: isize| -> (f64, f64) {
        if k < 0 {
            (-r[1], z[1])
        } else if k as usize > n {
            (-r[n - 1], z[n - 1])
        } else {
            (r[k as usize], z[k as usize])
        }
    };
    let (mut v, mut m) = (0.0, 0.0);
    for j in 0..n {
        let hj = chord(j);
        // stencil abscissae relative to node j
        let hm = if j == 0 { chord(0) } else { chord(j - 1) };
        let hp = if j + 1 == n {
            chord(n - 1)
        } else {
            chord(j + 1)
        };
        let xs = [-hm, 0.0, hj, hj + hp];
        let ps = [
            node(j as isize - 1),
            node(j as isize),
            node(j as isize + 1),
            node(j as isize + 2),
        ];
        for (x, w) in GAUSS6 {
            let s = x * hj;
            // Lagrange basis and its derivative at s
            let (mut fr, mut fz, mut dz) = (0.0, 0.0, 0.0);
            for a in 0..4 {
                let mut la = 1.0;
                let mut da = 0.0;
                for b in 0..4 {
                    if b == a {
                        continue;
                    }
                    let den = xs[a] - xs[b];
                    // product rule for the derivative
                    let mut term = 1.0 / den;
                    for c in 0..4 {
                        if c != a && c != b {
                            term *= (s - xs[c]) / (xs[a] - xs[c]);
                        }
                    }
                    da += term;
                    la *= (s - xs[b]) / den;
                }
                fr += la * ps[a].0;
                fz += la * ps[a].1;
                dz += da * ps[a].1;
            }
            let f = -w * hj * fr * fr * dz;
            v += f;
            m += f * fz;
        }
    }
    (std::f64::consts::PI * v, std::f64::consts::PI * m)
}

/// Cumulative chord arc length, `s[0] = 0`.
pub fn arc_lengths(r: &[f64], z: &[f64], s: &mut [f64]) {
    s[0] = 0.0;
    for k in 1..r.len() {
        s[k] = s[k - 1] + (r[k] - r[k - 1]).hypot(z[k] - z[k - 1]);
    }
}

/// Parity of a nodal quantity under reflection through the axis at the poles.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parity {
    /// `f(-r) = f(r)` (z, phi).
    Even,
    /// `f(-r) = -f(r)` (r).
    Odd,
}

/// d f / ds at the nodes by three-point central differences on the non-uniform arc length, with
/// mirror ghost nodes at the poles.
pub fn central_derivative(s: &[f64], f: &[f64], parity: Parity, out: &mut [f64]) {
    let n = f.len();
    let sign = if parity == Parity::Even { 1.0 } else { -1.0 };
    for i in 0..n {
        let (hm, fm) = if i == 0 {
            (s[1] - s[0], sign * f[1])
        } else {
            (s[i] - s[i - 1], f[i - 1])
        };
        let (hp, fp) = if i == n - 1 {
            (s[n - 1] - s[n - 2], sign * f[n - 2])
        } else {
            (s[i + 1] - s[i], f[i + 1])
        };
        out[i] = (hm * hm * fp - hp * hp * fm + (hp * hp - hm * hm) * f[i]) / (hm * hp * (hm + hp));
    }
}

/// Workspace for periodic cubic splines over the closed meridian (the node set mirrored through
/// the axis, so the spline has the right even/odd symmetry at both poles).
#[derive(Debug, Clone)]
pub struct SplineWork {
    s: Vec<f64>,
    f: Vec<f64>,
    lo: Vec<f64>,
    di: Vec<f64>,
    up: Vec<f64>,
    rhs: Vec<f64>,
    u: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    cp: Vec<f64>,
}

impl SplineWork {
    /// Workspace for `n_nodes` surface nodes (poles included).
    pub fn new(n_nodes: usize) -> Self {
        let m = 2 * (n_nodes - 1);
        let v = || vec![0.0; m];
        SplineWork {
            s: v(),
            f: v(),
            lo: v(),
            di: v(),
            up: v(),
            rhs: v(),
            u: v(),
            y: v(),
            z: v(),
            cp: v(),
        }
    }

    /// d f / ds at the nodes from the periodic cubic spline through the mirrored node set.
    pub fn derivative(&mut self, s: &[f64], f: &[f64], parity: Parity, out: &mut [f64]) {
        let n = f.len() - 1; // panels
        let m = 2 * n;
        let sign = if parity == Parity::Even { 1.0 } else { -1.0 };
        let total = s[n];
        for k in 0..=n {
            self.s[k % m] = s[k];
            self.f[k % m] = f[k];
        }
        for j in 1..n {
            self.s[n + j] = 2.0 * total - s[n - j];
            self.f[n + j] = sign * f[n - j];
        }
        let period = 2.0 * total;
        let h = |k: usize, sv: &[f64]| -> f64 {
            let k1 = (k + 1) % m;
            let d = sv[k1] - sv[k];
            if k1 == 0 {
                d + period
            } else {
                d
            }
        };
        // slopes: h_k m_{k-1} + 2 (h_{k-1} + h_k) m_k + h_{k-1} m_{k+1}
        //       = 3 (h_k d_{k-1} + h_{k-1} d_k), d_k = (f_{k+1} - f_k)/h_k
        for k in 0..m {
            let km = (k + m - 1) % m;
            let kp = (k + 1) % m;
            let hm = h(km, &self.s);
            let hk = h(k, &self.s);
            let dm = (self.f[k] - self.f[km]) / hm;
            let dk = (self.f[kp] - self.f[k]) / hk;
            self.lo[k] = hk;
            self.di[k] = 2.0 * (hm + hk);
            self.up[k] = hm;
            self.rhs[k] = 3.0 * (hk * dm + hm * dk);
        }
        cyclic_tridiagonal(
            &self.lo,
            &self.di,
            &self.up,
            &self.rhs,
            &mut self.u,
            &mut self.y,
            &mut self.z,
            &mut self.cp,
        );
        out[..=n].copy_from_slice(&self.u[..=n]);
    }
}

/// Solve the cyclic tridiagonal system `lo[k] x[k-1] + di[k] x[k] + up[k] x[k+1] = rhs[k]`
/// (indices mod n) by Sherman-Morrison; `x` receives the solution.
#[allow(clippy::too_many_arguments)]
fn cyclic_tridiagonal(
    lo: &[f64],
    di: &[f64],
    up: &[f64],
    rhs: &[f64],
    x: &mut [f64],
    y: &mut [f64],
    z: &mut [f64],
    cp: &mut [f64],
) {
    let n = di.len();
    let alpha = up[n - 1]; // A[n-1][0]
    let beta = lo[0]; // A[0][n-1]
    let gamma = -di[0];
    // modified diagonal
    let bb = |k: usize| -> f64 {
        if k == 0 {
            di[0] - gamma
        } else if k == n - 1 {
            di[n - 1] - alpha * beta / gamma
        } else {
            di[k]
        }
    };
    // Thomas for y (rhs) and z (u vector)
    let solve = |d: &dyn Fn(usize) -> f64, out: &mut [f64], cp: &mut [f64]| {
        cp[0] = up[0] / bb(0);
        out[0] = d(0) / bb(0);
        for k in 1..n {
            let den = bb(k) - lo[k] * cp[k - 1];
            cp[k] = up[k] / den;
            out[k] = (d(k) - lo[k] * out[k - 1]) / den;
        }
        for k in (0..n - 1).rev() {
            out[k] -= cp[k] * out[k + 1];
        }
    };
    solve(&|k| rhs[k], y, cp);
    solve(
        &|k| {
            if k == 0 {
                gamma
            } else if k == n - 1 {
                alpha
            } else {
                0.0
            }
        },
        z,
        cp,
    );
    let fact = (y[0] + beta * y[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
    for k in 0..n {
        x[k] = y[k] - fact * z[k];
    }
}

/// Five-point smoothing of Longuet-Higgins & Cokelet (1976) applied to interior nodes, with the
/// mirror extension at the poles: `f_j <- (-f_{j-2} + 4 f_{j-1} + 10 f_j + 4 f_{j+1} - f_{j+2}) / 16`.
/// `tmp` must hold `f.len()` values.
pub fn smooth5(f: &mut [f64], parity: Parity, tmp: &mut [f64]) {
    let n = f.len();
    if n < 5 {
        return;
    }
    let sign = if parity == Parity::Even { 1.0 } else { -1.0 };
    let at = |k: isize| -> f64 {
        if k < 0 {
            sign * f[(-k) as usize]
        } else if k as usize >= n {
            sign * f[2 * (n - 1) - k as usize]
        } else {
            f[k as usize]
        }
    };
    for j in 0..n {
        let i = j as isize;
        tmp[j] = (-at(i - 2) + 4.0 * at(i - 1) + 10.0 * at(i) + 4.0 * at(i + 1) - at(i + 2)) / 16.0;
    }
    f.copy_from_slice(&tmp[..n]);
    if parity == Parity::Odd {
        f[0] = 0.0;
        f[n - 1] = 0.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sphere(n: usize, r0: f64, z0: f64) -> (Vec<f64>, Vec<f64>) {
        let r = (0..=n)
            .map(|k| r0 * (PI * k as f64 / n as f64).sin())
            .collect();
        let z = (0..=n)
            .map(|k| z0 + r0 * (PI * k as f64 / n as f64).cos())
            .collect();
        (r, z)
    }

    #[test]
    fn sphere_volume_and_centroid() {
        for n in [16usize, 32, 64] {
            let (r, z) = sphere(n, 0.7, 1.5);
            let v = volume(&r, &z);
            let exact = 4.0 / 3.0 * PI * 0.343;
            assert!((v - exact).abs() / exact < 5.0 / (n * n) as f64);
            assert!((centroid_z(&r, &z) - 1.5).abs() < 1e-12);
        }
    }

    #[test]
    fn cubic_volume_converges_at_fourth_order() {
        // graded nodes on a sphere and on an oblate spheroid (semi-axes 0.7 and 0.5)
        let exact = [4.0 / 3.0 * PI * 0.343, 4.0 / 3.0 * PI * 0.49 * 0.5];
        for (case, (a, c)) in [(0.7, 0.7), (0.7, 0.5)].into_iter().enumerate() {
            let mut prev = None;
            for n in [8usize, 16, 32, 64] {
                let th: Vec<f64> = (0..=n)
                    .map(|k| {
                        let u = k as f64 / n as f64;
                        PI * u + 0.3 * (PI * u).sin()
                    })
                    .collect();
                let r: Vec<f64> = th.iter().map(|t| a * t.sin()).collect();
                let z: Vec<f64> = th.iter().map(|t| 1.5 + c * t.cos()).collect();
                let (v, m) = volume_cubic(&r, &z);
                let e = (v - exact[case]).abs() / exact[case];
                assert!((m / v - 1.5).abs() < 1e-3, "centroid {}", m / v);
                if let Some(p) = prev {
                    let o = f64::log2(p / e);
                    assert!(o > 3.5, "case {case}, n {n}: order {o} ({p} -> {e})");
                }
                prev = Some(e);
            }
        }
    }

    #[test]
    fn derivatives_on_sphere() {
        // phi = cos(theta) on the unit sphere: d phi / ds = -sin(theta) (s = theta)
        let n = 32;
        let (r, z) = sphere(n, 1.0, 0.0);
        let mut s = vec![0.0; n + 1];
        arc_lengths(&r, &z, &mut s);
        let phi: Vec<f64> = z.clone();
        let mut d1 = vec![0.0; n + 1];
        let mut d2 = vec![0.0; n + 1];
        central_derivative(&s, &phi, Parity::Even, &mut d1);
        let mut sw = SplineWork::new(n + 1);
        sw.derivative(&s, &phi, Parity::Even, &mut d2);
        let scale = s[n] / PI; // chord length vs arc
        let (mut e1, mut e2) = (0.0f64, 0.0f64);
        for k in 0..=n {
            let th = PI * k as f64 / n as f64;
            let exact = -th.sin() / scale;
            e1 = e1.max((d1[k] - exact).abs());
            e2 = e2.max((d2[k] - exact).abs());
        }
        assert!(e1 < 5e-3, "central {e1}");
        assert!(e2 < 1e-4, "spline {e2}");
        // odd parity: r' at the north pole is 1
        sw.derivative(&s, &r, Parity::Odd, &mut d2);
        assert!((d2[0] * scale - 1.0).abs() < 1e-4);
        assert!((d2[n] * scale + 1.0).abs() < 1e-4);
    }

    #[test]
    fn smoothing_keeps_quadratics() {
        let f0: Vec<f64> = (0..11).map(|k| (k as f64).powi(2) * 0.01 + 0.3).collect();
        let mut f = f0.clone();
        let mut tmp = vec![0.0; 11];
        smooth5(&mut f, Parity::Even, &mut tmp);
        for k in 2..9 {
            assert!((f[k] - f0[k]).abs() < 1e-14);
        }
    }
}
