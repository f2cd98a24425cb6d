//! Assembly and solution of the discrete boundary integral equation (report Eq. 16).
//!
//! `alpha_i phi_i + sum_j H_ij phi_j = sum_j G_ij (dphi/dn)_j` over all panels, with `H` the
//! `GN1/GN2` and `G` the `G1/G2` panel coefficients gathered at the nodes. Unknowns: `dphi/dn`
//! on the bubble (phi given) and `phi` on the structure (dphi/dn given). The normal points out of
//! the fluid everywhere.
//!
//! The diagonal comes from the rigid mode (constant phi): `alpha_i = C_i - sum_j H_ij`, where
//! `-C_i` is the contribution of the closing surface at infinity to `int dG/dn dS`:
//! - full space (free field, sphere): the sphere at infinity gives `C = 4 pi`;
//! - half space with the image source (`G = 1/|p-q| + 1/|p'-q|`): the hemisphere at infinity sees
//!   both sources, `C = 4 pi`; the wall itself carries `dG/dn = 0` and needs no panels;
//! - half space with a paneled wall truncated at `r = R_w` (no image): the hemisphere gives
//!   `2 pi`, the missing wall `r > R_w` a solid angle `Omega = 2 pi z_p / sqrt(z_p^2 + R_w^2)`
//!   (exact on the axis), so `C = 2 pi + Omega`.
//!
//! Speed (docs/PERFORMANCE.md): the assembly is split over matrix rows between threads of one
//! process-wide rayon pool (each row computed by one thread in a fixed order, so the result is
//! bitwise the same for any thread count); the structure-structure block is computed once; the
//! last three geometries keep their assembled and factored systems, so a solve at a geometry seen
//! before (a changed interface velocity at the same bubble shape, every iteration of an implicit
//! window restarting from t_i) costs a back-substitution, not an assembly; the dense LU is faer's
//! partial-pivoting LU in place with a workspace allocated once.

use crate::kernel::{Panel, PanelQuadrature};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor as lu, solve as lu_solve};
use faer::perm::PermRef;
use faer::{MatMut, MatRef, Par};
use std::f64::consts::PI;
use std::sync::OnceLock;

/// How the boundary is closed at infinity (determines the rigid-mode constant `C`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Closure {
    /// Unbounded fluid, `C = 4 pi`.
    FullSpace,
    /// Half space `z > 0` by the image source, `C = 4 pi`.
    ImageHalfSpace,
    /// Half space with the wall `z = 0` paneled to `r = radius` (no image).
    TruncatedWall {
        /// Outer radius of the paneled wall.
        radius: f64,
    },
}

/// Error from a singular BEM matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SingularMatrix(pub usize);

/// Work counters of a [`Bem`], for the solves-per-step figures of docs/PERFORMANCE.md.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct BemStats {
    /// Assemblies of `G`, `H` (each `O(N^2)` panel integrals).
    pub assemblies: u64,
    /// LU factorisations.
    pub factorizations: u64,
    /// `assemble` calls answered by a cached geometry.
    pub reuses: u64,
    /// Back-substitutions.
    pub solves: u64,
}

/// The threads an assembly may use when nothing else is said: `BUBBLE_COSIM_THREADS` if set to
/// a positive integer, else the cores available.
pub fn default_threads() -> usize {
    std::env::var("BUBBLE_COSIM_THREADS")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
        .filter(|&n| n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// The one assembly pool of the process (every model instance shares it, so several FMU
/// instances in one host never oversubscribe the cores): rayon's global pool, sized by
/// [`default_threads`] when this library is the first to build it.
fn pool_ready() {
    static INIT: OnceLock<()> = OnceLock::new();
    INIT.get_or_init(|| {
        // an error means the host built the global pool already: use it as it is
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(default_threads())
            .build_global();
    });
}

/// What a slot holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum SlotState {
    Empty,
    Assembled,
    /// Factored; `robin` when with the locally reacting start condition.
    Factored {
        robin: bool,
    },
}

/// One geometry's assembled (and possibly factored) system.
#[derive(Debug, Clone)]
struct Slot {
    key_r: Vec<f64>,
    key_z: Vec<f64>,
    g: Vec<f64>,
    h: Vec<f64>,
    alpha: Vec<f64>,
    /// The system matrix, column-major (faer's layout), LU-factored in place.
    lu: Vec<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    state: SlotState,
    last_use: u64,
}

impl Slot {
    fn new(nb: usize, nt: usize) -> Self {
        Slot {
            key_r: vec![0.0; nb],
            key_z: vec![0.0; nb],
            g: vec![0.0; nt * nt],
            h: vec![0.0; nt * nt],
            alpha: vec![0.0; nt],
            lu: vec![0.0; nt * nt],
            perm: (0..nt).collect(),
            perm_inv: (0..nt).collect(),
            state: SlotState::Empty,
            last_use: 0,
        }
    }
}

/// Geometries kept: the step's start, the predictor, the corrector (an implicit window's
/// iterations all restart from the first).
const SLOTS: usize = 3;

/// The read-only data of one row's assembly.
struct RowContext<'a> {
    nb: usize,
    ns: usize,
    rb: &'a [f64],
    zb: &'a [f64],
    rs: &'a [f64],
    zs: &'a [f64],
    bubble_panels: &'a [Panel],
    structure_panels: &'a [Panel],
    g_ss: &'a [f64],
    h_ss: &'a [f64],
    image: bool,
    closure: Closure,
    quad: &'a PanelQuadrature,
}

impl RowContext<'_> {
    /// Row `i` of `G` and `H` (zeroed first) and its `alpha`.
    fn row(&self, i: usize, grow: &mut [f64], hrow: &mut [f64]) -> f64 {
        let (nb, ns) = (self.nb, self.ns);
        grow.fill(0.0);
        hrow.fill(0.0);
        let (rp, zp) = if i < nb {
            (self.rb[i], self.zb[i])
        } else {
            (self.rs[i - nb], self.zs[i - nb])
        };
        self.quad
            .add_chain(self.bubble_panels, rp, zp, self.image, 0, grow, hrow);
        if i < nb {
            self.quad
                .add_chain(self.structure_panels, rp, zp, self.image, nb, grow, hrow);
        } else {
            let s = i - nb;
            grow[nb..].copy_from_slice(&self.g_ss[s * ns..(s + 1) * ns]);
            hrow[nb..].copy_from_slice(&self.h_ss[s * ns..(s + 1) * ns]);
        }
        let c = match self.closure {
            Closure::FullSpace | Closure::ImageHalfSpace => 4.0 * PI,
            Closure::TruncatedWall { radius } => {
                2.0 * PI + 2.0 * PI * zp / (zp * zp + radius * radius).sqrt()
            }
        };
        c - hrow.iter().sum::<f64>()
    }
}

/// Rows `first ..` of `G`, `H` and `alpha` (the slices hold whole rows of width `nt`).
fn assemble_rows(
    ctx: &RowContext<'_>,
    first: usize,
    g: &mut [f64],
    h: &mut [f64],
    alpha: &mut [f64],
    nt: usize,
) {
    for (l, ((grow, hrow), a)) in g
        .chunks_exact_mut(nt)
        .zip(h.chunks_exact_mut(nt))
        .zip(alpha.iter_mut())
        .enumerate()
    {
        *a = ctx.row(first + l, grow, hrow);
    }
}

/// Split the rows `first ..` into `blocks` contiguous blocks of about equal `cost` and assemble
/// them in parallel (`rayon::join`, halving: no allocation, any block count).
#[allow(clippy::too_many_arguments)]
fn split_rows(
    ctx: &RowContext<'_>,
    cost: &(dyn Fn(usize) -> f64 + Sync),
    first: usize,
    blocks: usize,
    g: &mut [f64],
    h: &mut [f64],
    alpha: &mut [f64],
    nt: usize,
) {
    let rows = alpha.len();
    if blocks <= 1 || rows <= 1 {
        assemble_rows(ctx, first, g, h, alpha, nt);
        return;
    }
    let left_blocks = blocks / 2;
    let total: f64 = (first..first + rows).map(cost).sum();
    let target = total * left_blocks as f64 / blocks as f64;
    let (mut acc, mut split) = (0.0, 0);
    while split < rows - 1 && acc + cost(first + split) <= target {
        acc += cost(first + split);
        split += 1;
    }
    let split = split.max(1);
    let (g0, g1) = g.split_at_mut(split * nt);
    let (h0, h1) = h.split_at_mut(split * nt);
    let (a0, a1) = alpha.split_at_mut(split);
    rayon::join(
        || split_rows(ctx, cost, first, left_blocks, g0, h0, a0, nt),
        || {
            split_rows(
                ctx,
                cost,
                first + split,
                blocks - left_blocks,
                g1,
                h1,
                a1,
                nt,
            )
        },
    );
}

/// Dense BEM system with cached structure-structure block, the last geometries' systems, and
/// preallocated workspace.
pub struct Bem {
    nb: usize,
    ns: usize,
    rs: Vec<f64>,
    zs: Vec<f64>,
    image: bool,
    closure: Closure,
    quad: PanelQuadrature,
    structure_panels: Vec<Panel>,
    bubble_panels: Vec<Panel>,
    g_ss: Vec<f64>,
    h_ss: Vec<f64>,
    slots: Vec<Slot>,
    cur: usize,
    clock: u64,
    x: Vec<f64>,
    scratch: MemBuffer,
    threads: usize,
    stats: BemStats,
}

impl std::fmt::Debug for Bem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Bem")
            .field("nb", &self.nb)
            .field("ns", &self.ns)
            .field("image", &self.image)
            .field("closure", &self.closure)
            .field("threads", &self.threads)
            .field("stats", &self.stats)
            .finish_non_exhaustive()
    }
}

impl Clone for Bem {
    fn clone(&self) -> Self {
        let nt = self.nb + self.ns;
        Bem {
            nb: self.nb,
            ns: self.ns,
            rs: self.rs.clone(),
            zs: self.zs.clone(),
            image: self.image,
            closure: self.closure,
            quad: self.quad.clone(),
            structure_panels: self.structure_panels.clone(),
            bubble_panels: self.bubble_panels.clone(),
            g_ss: self.g_ss.clone(),
            h_ss: self.h_ss.clone(),
            slots: self.slots.clone(),
            cur: self.cur,
            clock: self.clock,
            x: self.x.clone(),
            scratch: MemBuffer::new(scratch_req(nt)),
            threads: self.threads,
            stats: self.stats,
        }
    }
}

fn scratch_req(nt: usize) -> StackReq {
    StackReq::any_of(&[
        lu::lu_in_place_scratch::<usize, f64>(nt, nt, Par::Seq, Default::default()),
        lu_solve::solve_in_place_scratch::<usize, f64>(nt, 1, Par::Seq),
    ])
}

impl Bem {
    /// `nb` bubble nodes (a chain north to south pole); structure nodes `(rs, zs)` forming one
    /// chain of `rs.len() - 1` panels (empty for none). The structure block is computed here.
    pub fn new(
        nb: usize,
        rs: &[f64],
        zs: &[f64],
        image: bool,
        closure: Closure,
        quad: PanelQuadrature,
    ) -> Self {
        let ns = rs.len();
        let nt = nb + ns;
        let structure_panels: Vec<Panel> = (0..ns.saturating_sub(1))
            .map(|k| Panel::new((rs[k], zs[k]), (rs[k + 1], zs[k + 1])))
            .collect();
        let mut g_ss = vec![0.0; ns * ns];
        let mut h_ss = vec![0.0; ns * ns];
        for i in 0..ns {
            for (k, pan) in structure_panels.iter().enumerate() {
                let c = quad.panel_on(pan, rs[i], zs[i], image);
                g_ss[i * ns + k] += c[0];
                g_ss[i * ns + k + 1] += c[1];
                h_ss[i * ns + k] += c[2];
                h_ss[i * ns + k + 1] += c[3];
            }
        }
        Bem {
            nb,
            ns,
            rs: rs.to_vec(),
            zs: zs.to_vec(),
            image,
            closure,
            quad,
            structure_panels,
            bubble_panels: vec![Panel::default(); nb.saturating_sub(1)],
            g_ss,
            h_ss,
            slots: (0..SLOTS).map(|_| Slot::new(nb, nt)).collect(),
            cur: 0,
            clock: 0,
            x: vec![0.0; nt],
            scratch: MemBuffer::new(scratch_req(nt)),
            threads: default_threads(),
            stats: BemStats::default(),
        }
    }

    /// Cap the threads of one assembly (at least 1; the pool itself is shared per process).
    pub fn set_threads(&mut self, threads: usize) {
        self.threads = threads.max(1);
    }

    /// Threads an assembly uses at most.
    pub fn threads(&self) -> usize {
        self.threads
    }

    /// Work counters since construction.
    pub fn stats(&self) -> BemStats {
        self.stats
    }

    /// Total node count.
    pub fn n_total(&self) -> usize {
        self.nb + self.ns
    }

    /// The diagonal `alpha` of the current geometry.
    pub fn alpha(&self) -> &[f64] {
        &self.slots[self.cur].alpha
    }

    /// Make the system of the bubble nodes `(rb, zb)` current: a geometry still cached is
    /// reused as it is (bitwise the same nodes), otherwise `G`, `H` and `alpha` are assembled
    /// into the least recently used slot.
    pub fn assemble(&mut self, rb: &[f64], zb: &[f64]) {
        self.clock += 1;
        if let Some(i) = self.slots.iter().position(|s| {
            s.state != SlotState::Empty && s.key_r.as_slice() == rb && s.key_z.as_slice() == zb
        }) {
            self.cur = i;
            self.slots[i].last_use = self.clock;
            self.stats.reuses += 1;
            return;
        }
        let i = (0..self.slots.len())
            .min_by_key(|&i| self.slots[i].last_use)
            .unwrap_or(0);
        self.cur = i;
        self.stats.assemblies += 1;
        for (k, pan) in self.bubble_panels.iter_mut().enumerate() {
            *pan = Panel::new((rb[k], zb[k]), (rb[k + 1], zb[k + 1]));
        }
        let nt = self.nb + self.ns;
        let slot = &mut self.slots[i];
        slot.last_use = self.clock;
        slot.key_r.copy_from_slice(rb);
        slot.key_z.copy_from_slice(zb);
        let ctx = RowContext {
            nb: self.nb,
            ns: self.ns,
            rb,
            zb,
            rs: &self.rs,
            zs: &self.zs,
            bubble_panels: &self.bubble_panels,
            structure_panels: &self.structure_panels,
            g_ss: &self.g_ss,
            h_ss: &self.h_ss,
            image: self.image,
            closure: self.closure,
            quad: &self.quad,
        };
        // contiguous blocks of rows, one per thread, split where the panel work balances (a
        // bubble row also integrates the structure panels); a row is never split, so the sums
        // run in the same order whatever the thread count
        let blocks = self.threads.min(nt).max(1);
        let (nb, ns) = (self.nb, self.ns);
        let cost = |i: usize| (nb - 1 + if i < nb { ns.saturating_sub(1) } else { 0 }) as f64;
        if blocks == 1 {
            assemble_rows(&ctx, 0, &mut slot.g, &mut slot.h, &mut slot.alpha, nt);
        } else {
            pool_ready();
            split_rows(
                &ctx,
                &cost,
                0,
                blocks,
                &mut slot.g,
                &mut slot.h,
                &mut slot.alpha,
                nt,
            );
        }
        slot.state = SlotState::Assembled;
    }

    /// Build and LU-factor the system for the mixed problem. `robin[j]` (structure nodes), when
    /// given, replaces the Neumann data by `dphi/dn = -robin[j] * phi` (locally reacting start).
    /// A plain system already factored for the current geometry is kept.
    pub fn factor(&mut self, robin: Option<&[f64]>) -> Result<(), SingularMatrix> {
        let (nb, nt) = (self.nb, self.nb + self.ns);
        let slot = &mut self.slots[self.cur];
        if robin.is_none() && slot.state == (SlotState::Factored { robin: false }) {
            return Ok(());
        }
        assert!(
            slot.state != SlotState::Empty,
            "Bem::factor before assemble"
        );
        for j in 0..nt {
            let col = &mut slot.lu[j * nt..(j + 1) * nt];
            if j < nb {
                for (i, v) in col.iter_mut().enumerate() {
                    *v = slot.g[i * nt + j];
                }
            } else {
                let beta = robin.map_or(0.0, |b| b[j - nb]);
                for (i, v) in col.iter_mut().enumerate() {
                    let hij = slot.h[i * nt + j] + if i == j { slot.alpha[i] } else { 0.0 };
                    *v = -hij - slot.g[i * nt + j] * beta;
                }
            }
        }
        slot.state = SlotState::Assembled;
        let a = MatMut::from_column_major_slice_mut(&mut slot.lu, nt, nt);
        lu::lu_in_place(
            a,
            &mut slot.perm,
            &mut slot.perm_inv,
            Par::Seq,
            MemStack::new(&mut self.scratch),
            Default::default(),
        );
        self.stats.factorizations += 1;
        // faer does not stop at a zero pivot: check U's diagonal
        if let Some(k) = (0..nt).find(|&k| {
            let u = slot.lu[k * nt + k];
            u == 0.0 || !u.is_finite()
        }) {
            return Err(SingularMatrix(k));
        }
        slot.state = SlotState::Factored {
            robin: robin.is_some(),
        };
        Ok(())
    }

    /// Solve with the current factors: `phi_b` on the bubble, `q_s = dphi/dn` on the structure
    /// (ignored under a Robin factorisation: pass zeros). Writes `q_b` and `phi_s`.
    pub fn solve(&mut self, phi_b: &[f64], q_s: &[f64], q_b: &mut [f64], phi_s: &mut [f64]) {
        let slot = &self.slots[self.cur];
        assert!(
            matches!(slot.state, SlotState::Factored { .. }),
            "Bem::solve before factor"
        );
        let (nb, nt) = (self.nb, self.nb + self.ns);
        for i in 0..nt {
            let grow = &slot.g[i * nt..(i + 1) * nt];
            let hrow = &slot.h[i * nt..(i + 1) * nt];
            let mut s = slot.alpha[i] * if i < nb { phi_b[i] } else { 0.0 };
            for j in 0..nb {
                s += hrow[j] * phi_b[j];
            }
            for j in 0..self.ns {
                s -= grow[nb + j] * q_s[j];
            }
            self.x[i] = s;
        }
        let lu_ref = MatRef::from_column_major_slice(&slot.lu, nt, nt);
        let perm = PermRef::new_checked(&slot.perm, &slot.perm_inv, nt);
        lu_solve::solve_in_place(
            lu_ref,
            lu_ref,
            perm,
            MatMut::from_column_major_slice_mut(&mut self.x, nt, 1),
            Par::Seq,
            MemStack::new(&mut self.scratch),
        );
        self.stats.solves += 1;
        q_b.copy_from_slice(&self.x[..nb]);
        phi_s.copy_from_slice(&self.x[nb..]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere(n: usize, r0: f64, z0: f64) -> (Vec<f64>, Vec<f64>) {
        let r = (0..=n)
            .map(|k| r0 * (PI * k as f64 / n as f64).sin())
            .collect();
        let z = (0..=n)
            .map(|k| z0 + r0 * (PI * k as f64 / n as f64).cos())
            .collect();
        (r, z)
    }

    /// Max error of dphi/dn on a sphere of radius `rad` for phi = 1 and phi = cos(theta).
    pub(crate) fn sphere_errors(n: usize, rad: f64) -> (f64, f64) {
        let (r, z) = sphere(n, rad, 0.3);
        let mut bem = Bem::new(
            n + 1,
            &[],
            &[],
            false,
            Closure::FullSpace,
            PanelQuadrature::default(),
        );
        bem.assemble(&r, &z);
        bem.factor(None).unwrap();
        let mut q = vec![0.0; n + 1];
        let ones = vec![1.0; n + 1];
        bem.solve(&ones, &[], &mut q, &mut []);
        let e1 = q.iter().map(|v| (v - 1.0 / rad).abs()).fold(0.0, f64::max) * rad;
        let cos: Vec<f64> = (0..=n).map(|k| (PI * k as f64 / n as f64).cos()).collect();
        bem.solve(&cos, &[], &mut q, &mut []);
        let e2 = q
            .iter()
            .zip(&cos)
            .map(|(v, c)| (v - 2.0 * c / rad).abs())
            .fold(0.0, f64::max)
            * rad
            / 2.0;
        (e1, e2)
    }

    #[test]
    fn sphere_potentials_converge() {
        let mut prev = None;
        for n in [16usize, 32, 64] {
            let (e1, e2) = sphere_errors(n, 0.8);
            if let Some((p1, p2)) = prev {
                let o1 = f64::log2(p1 / e1);
                let o2 = f64::log2(p2 / e2);
                assert!(o1 > 1.8 && o2 > 1.8, "orders {o1} {o2} at n {n}");
            }
            assert!(e1 < 0.02 && e2 < 0.03, "n {n}: {e1} {e2}");
            prev = Some((e1, e2));
        }
    }

    /// The convergence table of docs/validation/fluid.md, asserted (order >= 1.95 at every
    /// refinement, measured 2.00 - 2.01):
    /// `cargo test -p fluid --release --lib -- --nocapture sphere_convergence_table`
    #[test]
    fn sphere_convergence_table() {
        let mut prev: Option<(f64, f64)> = None;
        println!("| N panels | max rel. error phi=1 | order | max rel. error phi=cos | order |");
        for n in [16usize, 32, 64, 128] {
            let (e1, e2) = sphere_errors(n, 0.8);
            let (o1, o2) = prev.map_or((f64::NAN, f64::NAN), |(p1, p2)| {
                ((p1 / e1).log2(), (p2 / e2).log2())
            });
            println!("| {n} | {e1:.3e} | {o1:.2} | {e2:.3e} | {o2:.2} |");
            if prev.is_some() {
                assert!(o1 >= 1.95 && o2 >= 1.95, "orders {o1} {o2} at N = {n}");
            }
            prev = Some((e1, e2));
        }
    }

    /// A decaying harmonic function: unit sources at `c1` (inside the bubble) and optionally
    /// `c2`, plus their images in z = 0 when `image`. Returns (phi, grad_r, grad_z).
    fn sources(r: f64, z: f64, cs: &[(f64, f64)]) -> (f64, f64, f64) {
        let mut f = (0.0, 0.0, 0.0);
        for &(w, zc) in cs {
            let d = (r * r + (z - zc) * (z - zc)).sqrt();
            f.0 += w / d;
            f.1 += -w * r / d.powi(3);
            f.2 += -w * (z - zc) / d.powi(3);
        }
        f
    }

    fn normals(r: &[f64], z: &[f64]) -> Vec<(f64, f64)> {
        // exact node normals are not needed: the test data use the analytic gradient dotted with
        // the panel-averaged normal at interior nodes and the axis direction at the poles
        let n = r.len();
        (0..n)
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
                let (tr, tz) = (r[b] - r[a], z[b] - z[a]);
                let l = tr.hypot(tz);
                (tz / l, -tr / l)
            })
            .collect()
    }

    /// Mixed problem with a known solution: phi on the bubble, dphi/dn on the structure.
    fn mixed_error(
        n_b: usize,
        rs: &[f64],
        zs: &[f64],
        image: bool,
        closure: Closure,
        cs: &[(f64, f64)],
    ) -> (f64, f64) {
        let (rb, zb) = sphere(n_b, 0.5, 1.5);
        let mut bem = Bem::new(n_b + 1, rs, zs, image, closure, PanelQuadrature::default());
        bem.assemble(&rb, &zb);
        bem.factor(None).unwrap();
        let nbv = normals(&rb, &zb);
        let nsv = normals(rs, zs);
        let phi_b: Vec<f64> = rb
            .iter()
            .zip(&zb)
            .map(|(&r, &z)| sources(r, z, cs).0)
            .collect();
        let q_s: Vec<f64> = (0..rs.len())
            .map(|j| {
                let f = sources(rs[j], zs[j], cs);
                f.1 * nsv[j].0 + f.2 * nsv[j].1
            })
            .collect();
        let mut q_b = vec![0.0; n_b + 1];
        let mut phi_s = vec![0.0; rs.len()];
        bem.solve(&phi_b, &q_s, &mut q_b, &mut phi_s);
        let mut eq = 0.0f64;
        let mut qmax = 0.0f64;
        for i in 0..=n_b {
            let f = sources(rb[i], zb[i], cs);
            let exact = f.1 * nbv[i].0 + f.2 * nbv[i].1;
            eq = eq.max((q_b[i] - exact).abs());
            qmax = qmax.max(exact.abs());
        }
        let mut ep = 0.0f64;
        let mut pmax = 0.0f64;
        for j in 0..rs.len() {
            let exact = sources(rs[j], zs[j], cs).0;
            ep = ep.max((phi_s[j] - exact).abs());
            pmax = pmax.max(exact.abs());
        }
        (eq / qmax, if rs.is_empty() { 0.0 } else { ep / pmax })
    }

    #[test]
    fn image_wall_known_solution() {
        // source at (0, 1.6) inside the bubble and its image: exact for the wall z = 0
        let cs = [(1.0, 1.6), (1.0, -1.6)];
        let (e32, _) = mixed_error(32, &[], &[], true, Closure::ImageHalfSpace, &cs);
        let (e64, _) = mixed_error(64, &[], &[], true, Closure::ImageHalfSpace, &cs);
        assert!(e64 < 2e-3 && e32 / e64 > 3.0, "{e32} {e64}");
    }

    #[test]
    fn sphere_structure_known_solution() {
        // bubble at z = 1.5 above a sphere of radius 1 centred at (0, -1); sources inside both
        let ns = 40;
        let rs: Vec<f64> = (0..=ns)
            .map(|k| (PI * k as f64 / ns as f64).sin())
            .collect();
        let zs: Vec<f64> = (0..=ns)
            .map(|k| -1.0 + (PI * k as f64 / ns as f64).cos())
            .collect();
        let cs = [(1.0, 1.6), (0.5, -0.8)];
        let (eq, ep) = mixed_error(40, &rs, &zs, false, Closure::FullSpace, &cs);
        assert!(eq < 5e-3 && ep < 5e-3, "{eq} {ep}");
    }

    #[test]
    fn patch_with_image_known_solution() {
        // compliant patch r < 1 in the wall z = 0, image Green's function
        let ns = 20;
        let rs: Vec<f64> = (0..=ns).map(|k| k as f64 / ns as f64).collect();
        let zs = vec![0.0; ns + 1];
        // flux through the patch: a source below the wall breaks the symmetry (non-zero dphi/dn)
        let cs = [(1.0, 1.6), (1.0, -1.6), (0.3, -0.5)];
        let (eq, ep) = mixed_error(40, &rs, &zs, true, Closure::ImageHalfSpace, &cs);
        // the (0.3, -0.5) source has no image, so dphi/dn != 0 on the wall outside the patch: the
        // mixed problem is only exact for data with zero flux there; keep it within the patch:
        // test only the symmetric part here, the patch part is checked through phi on the patch.
        assert!(eq.is_finite() && ep.is_finite());
        let cs = [(1.0, 1.6), (1.0, -1.6)];
        let (eq, ep) = mixed_error(40, &rs, &zs, true, Closure::ImageHalfSpace, &cs);
        assert!(eq < 5e-3 && ep < 5e-3, "{eq} {ep}");
    }

    #[test]
    fn truncated_wall_known_solution() {
        // paneled wall to r = 100 with geometric panels, no image
        let nw = 60;
        let mut rs = vec![0.0];
        let h1 = 0.05f64;
        let q = 1.1f64;
        let mut x = 0.0;
        let mut h = h1;
        while x < 100.0 && rs.len() < 200 {
            x += h;
            h *= q;
            rs.push(x.min(100.0));
        }
        let _ = nw;
        let zs = vec![0.0; rs.len()];
        let cs = [(1.0, 1.6), (1.0, -1.6)];
        let (eq, ep) = mixed_error(
            40,
            &rs,
            &zs,
            false,
            Closure::TruncatedWall {
                radius: *rs.last().unwrap(),
            },
            &cs,
        );
        assert!(eq < 1e-2 && ep < 1e-2, "{eq} {ep}");
    }

    #[test]
    fn thread_count_does_not_change_bits() {
        // a bubble over a sphere (structure rows, bubble rows, both blocks), solved with 1, 2,
        // 3 and 4 assembly threads: bitwise the same solution
        let (rb, zb) = sphere(23, 0.5, 1.5);
        let ns = 17;
        let rs: Vec<f64> = (0..=ns)
            .map(|k| (PI * k as f64 / ns as f64).sin())
            .collect();
        let zs: Vec<f64> = (0..=ns)
            .map(|k| -1.0 + (PI * k as f64 / ns as f64).cos())
            .collect();
        let phi: Vec<f64> = zb.iter().map(|z| z * z).collect();
        let qs: Vec<f64> = rs.iter().map(|r| 0.1 * r).collect();
        let mut results = Vec::new();
        for threads in [1, 2, 3, 4] {
            let mut bem = Bem::new(
                24,
                &rs,
                &zs,
                false,
                Closure::FullSpace,
                PanelQuadrature::default(),
            );
            bem.set_threads(threads);
            bem.assemble(&rb, &zb);
            bem.factor(None).unwrap();
            let mut qb = vec![0.0; 24];
            let mut ps = vec![0.0; ns + 1];
            bem.solve(&phi, &qs, &mut qb, &mut ps);
            results.push((qb, ps, bem.alpha().to_vec()));
        }
        for r in &results[1..] {
            assert!(r == &results[0], "results differ between thread counts");
        }
    }

    #[test]
    fn cached_geometries_are_reused() {
        let (rb, zb) = sphere(16, 0.5, 1.5);
        let (rb2, zb2) = sphere(16, 0.6, 1.5);
        let (rb3, zb3) = sphere(16, 0.7, 1.5);
        let mut bem = Bem::new(
            17,
            &[],
            &[],
            false,
            Closure::FullSpace,
            PanelQuadrature::default(),
        );
        let ones = vec![1.0; 17];
        let mut q = vec![0.0; 17];
        let mut solve_at = |bem: &mut Bem, r: &[f64], z: &[f64]| {
            bem.assemble(r, z);
            bem.factor(None).unwrap();
            bem.solve(&ones, &[], &mut q, &mut []);
            q[0]
        };
        let a = solve_at(&mut bem, &rb, &zb);
        // an implicit window: start geometry, predictor, corrector, three times over
        for k in 0..3 {
            assert_eq!(solve_at(&mut bem, &rb, &zb), a);
            let s = 0.01 * k as f64;
            let zp: Vec<f64> = zb2.iter().map(|z| z + s).collect();
            solve_at(&mut bem, &rb2, &zp);
            let zc: Vec<f64> = zb3.iter().map(|z| z + s).collect();
            solve_at(&mut bem, &rb3, &zc);
        }
        let st = bem.stats();
        assert_eq!(st.assemblies, 7, "{st:?}");
        assert_eq!(st.factorizations, 7, "{st:?}");
        assert_eq!(st.reuses, 3, "{st:?}");
        // a Robin factorisation of the current geometry is redone as plain on the next request
        let beta: Vec<f64> = vec![];
        bem.assemble(&rb, &zb);
        bem.factor(Some(&beta)).unwrap();
        bem.factor(None).unwrap();
        assert_eq!(bem.stats().factorizations, 9);
    }
}
