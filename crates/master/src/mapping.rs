//! Mapping of interface fields between two node sets on the same meridian curve (fluid panels and
//! structure nodes), by linear interpolation in normalised arc length measured from the first node
//! (the axis or the north pole): two samplings of one curve have slightly different chord lengths,
//! so the ends are matched exactly by normalising. When the node sets coincide the map is the
//! identity, bit for bit.

/// A precomputed linear map `target = W source`, two weights per target node.
#[derive(Debug, Clone, PartialEq)]
pub struct ArcLengthMap {
    identity: bool,
    /// (left source index, weight of left, weight of right)
    rows: Vec<(usize, f64, f64)>,
    n_source: usize,
}

/// Arc length from the first node, divided by the total (0 .. 1).
fn arc_length(r: &[f64], z: &[f64]) -> Vec<f64> {
    let mut s = Vec::with_capacity(r.len());
    let mut acc = 0.0;
    for i in 0..r.len() {
        if i > 0 {
            acc += (r[i] - r[i - 1]).hypot(z[i] - z[i - 1]);
        }
        s.push(acc);
    }
    if acc > 0.0 {
        s.iter_mut().for_each(|x| *x /= acc);
    }
    s
}

impl ArcLengthMap {
    /// Map from nodes (`rs`, `zs`) to nodes (`rt`, `zt`). Nodes coincide (identity) when the counts
    /// match and every pair is within `1e-9` of the interface length.
    pub fn new(rs: &[f64], zs: &[f64], rt: &[f64], zt: &[f64]) -> Self {
        let ss = arc_length(rs, zs);
        let st = arc_length(rt, zt);
        let scale = rs
            .iter()
            .chain(zs)
            .fold(0.0f64, |a, x| a.max(x.abs()))
            .max(1e-300);
        let identity = rs.len() == rt.len()
            && rs
                .iter()
                .zip(zs)
                .zip(rt.iter().zip(zt))
                .all(|((a, b), (c, d))| (a - c).hypot(b - d) <= 1e-9 * scale);
        let mut rows = Vec::with_capacity(rt.len());
        for &s in &st {
            // Clamp beyond the ends (the two curves may end a rounding apart).
            let s = s.clamp(0.0, *ss.last().unwrap_or(&0.0));
            let k = match ss.iter().position(|&x| x > s) {
                Some(0) => 0,
                Some(k) => k - 1,
                None => ss.len().saturating_sub(2),
            };
            let k = k.min(ss.len().saturating_sub(2));
            let (a, b) = (ss[k], ss[(k + 1).min(ss.len() - 1)]);
            let w = if b > a { (s - a) / (b - a) } else { 0.0 };
            rows.push((k, 1.0 - w, w));
        }
        ArcLengthMap {
            identity,
            rows,
            n_source: rs.len(),
        }
    }

    /// Is this the identity (coinciding nodes)?
    pub fn is_identity(&self) -> bool {
        self.identity
    }

    /// `target = W source` (no allocation).
    pub fn apply(&self, source: &[f64], target: &mut [f64]) {
        debug_assert_eq!(source.len(), self.n_source);
        if self.identity {
            target.copy_from_slice(source);
            return;
        }
        for (t, &(k, wl, wr)) in target.iter_mut().zip(&self.rows) {
            let right = source[(k + 1).min(source.len() - 1)];
            *t = wl * source[k] + wr * right;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_when_nodes_coincide() {
        let r: Vec<f64> = (0..11).map(|i| i as f64 * 0.25).collect();
        let z = vec![0.0; 11];
        let m = ArcLengthMap::new(&r, &z, &r, &z);
        assert!(m.is_identity());
        let src: Vec<f64> = r.iter().map(|x| x.sin()).collect();
        let mut out = vec![0.0; 11];
        m.apply(&src, &mut out);
        assert_eq!(src, out);
    }

    #[test]
    fn non_matching_meshes_interpolate_linear_fields_exactly() {
        // A quarter circle sampled with 21 and 13 nodes: a field linear in arc length maps exactly.
        let arc = |n: usize| -> (Vec<f64>, Vec<f64>) {
            (0..n)
                .map(|i| {
                    let th = std::f64::consts::FRAC_PI_2 * i as f64 / (n - 1) as f64;
                    (4.0 * th.sin(), -4.0 + 4.0 * th.cos())
                })
                .unzip()
        };
        let (rs, zs) = arc(21);
        let (rt, zt) = arc(13);
        let m = ArcLengthMap::new(&rs, &zs, &rt, &zt);
        assert!(!m.is_identity());
        let s_src = super::arc_length(&rs, &zs);
        let s_tgt = super::arc_length(&rt, &zt);
        let src: Vec<f64> = s_src.iter().map(|s| 1.0 + 2.0 * s).collect();
        let mut out = vec![0.0; 13];
        m.apply(&src, &mut out);
        for (o, s) in out.iter().zip(&s_tgt) {
            assert!(
                (o - (1.0 + 2.0 * s)).abs() < 1e-12,
                "{o} vs {}",
                1.0 + 2.0 * s
            );
        }
        // And back: a smooth field round-trips to interpolation accuracy.
        let back = ArcLengthMap::new(&rt, &zt, &rs, &zs);
        let f: Vec<f64> = s_tgt.iter().map(|s| (0.5 * s).cos()).collect();
        let mut g = vec![0.0; 21];
        back.apply(&f, &mut g);
        for (gi, s) in g.iter().zip(&s_src) {
            assert!((gi - (0.5 * s).cos()).abs() < 2e-3);
        }
    }
}
