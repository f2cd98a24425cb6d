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

pub use crate::geometry::Surface;
use crate::kernel::{CurvePoint, Panel, PanelQuadrature, Segment, SplineFit};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor as lu, solve as lu_solve};
use faer::perm::PermRef;
use faer::{Mat, MatMut, MatRef, Par};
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

/// The first panel of the chain `(r, z)` whose squared length is zero, subnormal or not finite
/// (a NaN or infinite coordinate included): such a panel has no normal and its quadrature
/// intervals are NaN, so callers refuse the geometry before [`Bem::assemble`].
pub fn degenerate_panel(r: &[f64], z: &[f64]) -> Option<usize> {
    (1..r.len().min(z.len())).map(|k| k - 1).find(|&k| {
        let (dr, dz) = (r[k + 1] - r[k], z[k + 1] - z[k]);
        !(dr * dr + dz * dz).is_normal() || !r[k].is_finite() || !z[k].is_finite()
    })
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
    /// The spline segments and fit (empty / `None` for straight panels).
    segments: &'a [Segment],
    points: &'a [CurvePoint],
    fit: Option<&'a SplineFit>,
    structure_panels: &'a [Panel],
    g_ss: &'a [f64],
    h_ss: &'a [f64],
    image: bool,
    closure: Closure,
    quad: &'a PanelQuadrature,
}

impl RowContext<'_> {
    /// Row `i` of `G` and `H` (zeroed first) and its `alpha`; `curv` (`2 nb` values, empty for
    /// straight panels) is the spline's scratch.
    fn row(&self, i: usize, grow: &mut [f64], hrow: &mut [f64], curv: &mut [f64]) -> f64 {
        let (nb, ns) = (self.nb, self.ns);
        grow.fill(0.0);
        hrow.fill(0.0);
        let (rp, zp) = if i < nb {
            (self.rb[i], self.zb[i])
        } else {
            (self.rs[i - nb], self.zs[i - nb])
        };
        match self.fit {
            None => self
                .quad
                .add_chain(self.bubble_panels, rp, zp, self.image, 0, grow, hrow),
            Some(fit) => {
                curv.fill(0.0);
                let (gm, hm) = curv.split_at_mut(nb);
                self.quad.add_spline_chain(
                    self.segments,
                    self.points,
                    rp,
                    zp,
                    self.image,
                    &mut grow[..nb],
                    &mut hrow[..nb],
                    gm,
                    hm,
                );
                fit.fold(gm, &mut grow[..nb]);
                fit.fold(hm, &mut hrow[..nb]);
            }
        }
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

/// The rows of one block: `G`, `H` (width `nt`), `alpha` and the spline scratch (width `cw`).
struct Rows<'a> {
    g: &'a mut [f64],
    h: &'a mut [f64],
    alpha: &'a mut [f64],
    curv: &'a mut [f64],
    nt: usize,
    cw: usize,
}

impl<'a> Rows<'a> {
    fn split_at(self, k: usize) -> (Rows<'a>, Rows<'a>) {
        let (g0, g1) = self.g.split_at_mut(k * self.nt);
        let (h0, h1) = self.h.split_at_mut(k * self.nt);
        let (a0, a1) = self.alpha.split_at_mut(k);
        let (c0, c1) = self.curv.split_at_mut(k * self.cw);
        let (nt, cw) = (self.nt, self.cw);
        (
            Rows {
                g: g0,
                h: h0,
                alpha: a0,
                curv: c0,
                nt,
                cw,
            },
            Rows {
                g: g1,
                h: h1,
                alpha: a1,
                curv: c1,
                nt,
                cw,
            },
        )
    }
}

/// Rows `first ..` of `G`, `H` and `alpha` (the slices hold whole rows of width `nt`).
fn assemble_rows(ctx: &RowContext<'_>, first: usize, rows: Rows<'_>) {
    let cw = rows.cw;
    for (l, (grow, hrow)) in rows
        .g
        .chunks_exact_mut(rows.nt)
        .zip(rows.h.chunks_exact_mut(rows.nt))
        .enumerate()
    {
        let curv = &mut rows.curv[..cw];
        rows.alpha[l] = ctx.row(first + l, grow, hrow, curv);
    }
}

/// Split the rows `first ..` into `blocks` contiguous blocks of about equal `cost` and assemble
/// them in parallel (`rayon::join`, halving: no allocation, any block count).
fn split_rows(
    ctx: &RowContext<'_>,
    cost: &(dyn Fn(usize) -> f64 + Sync),
    first: usize,
    blocks: usize,
    block: Rows<'_>,
) {
    let rows = block.alpha.len();
    if blocks <= 1 || rows <= 1 {
        assemble_rows(ctx, first, block);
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
    let (b0, b1) = block.split_at(split);
    rayon::join(
        || split_rows(ctx, cost, first, left_blocks, b0),
        || split_rows(ctx, cost, first + split, blocks - left_blocks, b1),
    );
}

/// The panels of the chain of nodes `(r, z)`.
pub fn chain_panels(r: &[f64], z: &[f64]) -> Vec<Panel> {
    (0..r.len().saturating_sub(1))
        .map(|k| Panel::new((r[k], z[k]), (r[k + 1], z[k + 1])))
        .collect()
}

/// The structure-structure block `(G, H)` (row-major, `n x n` for the `n` nodes of one chain
/// `(rs, zs)`): the part of the system a [`Bem`] computes once, also the whole system of a
/// model that sees the structure alone (`crate::spherical`). Without the diagonal `alpha`.
pub fn structure_block(
    rs: &[f64],
    zs: &[f64],
    image: bool,
    quad: &PanelQuadrature,
) -> (Vec<f64>, Vec<f64>) {
    let ns = rs.len();
    let panels = chain_panels(rs, zs);
    let mut g_ss = vec![0.0; ns * ns];
    let mut h_ss = vec![0.0; ns * ns];
    for i in 0..ns {
        for (k, pan) in panels.iter().enumerate() {
            let c = quad.panel_on(pan, rs[i], zs[i], image);
            g_ss[i * ns + k] += c[0];
            g_ss[i * ns + k + 1] += c[1];
            h_ss[i * ns + k] += c[2];
            h_ss[i * ns + k + 1] += c[3];
        }
    }
    (g_ss, h_ss)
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
    surface: Surface,
    segments: Vec<Segment>,
    /// The regular rules' points on the segments ([`PanelQuadrature::tabulate`]).
    points: Vec<CurvePoint>,
    fit: Option<SplineFit>,
    /// One block of the spline's row scratch per thread (`2 nb` per row, all rows at once).
    curv: Vec<f64>,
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
            surface: self.surface,
            segments: self.segments.clone(),
            points: self.points.clone(),
            fit: self.fit.clone(),
            curv: self.curv.clone(),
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
        lu_solve::solve_in_place_scratch::<usize, f64>(nt, nt, Par::Seq),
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
        let structure_panels = chain_panels(rs, zs);
        let (g_ss, h_ss) = structure_block(rs, zs, image, &quad);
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
            surface: Surface::Linear,
            segments: Vec::new(),
            points: Vec::new(),
            fit: None,
            curv: Vec::new(),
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

    /// Represent the bubble by `surface` from the next assembly on (allocates the spline's
    /// workspace; the cached geometries are dropped).
    pub fn set_surface(&mut self, surface: Surface) {
        self.surface = surface;
        let (nb, nt) = (self.nb, self.nb + self.ns);
        match surface {
            Surface::Linear => {
                self.segments = Vec::new();
                self.points = Vec::new();
                self.fit = None;
                self.curv = Vec::new();
            }
            Surface::Spline => {
                self.segments = vec![Segment::default(); nb.saturating_sub(1)];
                self.points =
                    vec![CurvePoint::default(); nb.saturating_sub(1) * self.quad.tier_points()];
                self.fit = Some(SplineFit::new(nb));
                self.curv = vec![0.0; nt * 2 * nb];
            }
        }
        for s in &mut self.slots {
            s.state = SlotState::Empty;
        }
    }

    /// The bubble surface representation.
    pub fn surface(&self) -> Surface {
        self.surface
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
        if let Some(fit) = self.fit.as_mut() {
            fit.fit(rb, zb, &mut self.segments);
            self.quad.tabulate(&self.segments, &mut self.points);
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
            segments: &self.segments,
            points: &self.points,
            fit: self.fit.as_ref(),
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
        let cw = if self.fit.is_some() { 2 * nb } else { 0 };
        let rows = Rows {
            g: &mut slot.g,
            h: &mut slot.h,
            alpha: &mut slot.alpha,
            curv: &mut self.curv,
            nt,
            cw,
        };
        if blocks == 1 {
            assemble_rows(&ctx, 0, rows);
        } else {
            pool_ready();
            split_rows(&ctx, &cost, 0, blocks, rows);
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
        substitute(
            slot,
            MatMut::from_column_major_slice_mut(&mut self.x, nt, 1),
            &mut self.scratch,
        );
        self.stats.solves += 1;
        q_b.copy_from_slice(&self.x[..nb]);
        phi_s.copy_from_slice(&self.x[nb..]);
    }

    /// The structure potentials' response to unit structure fluxes, all at once: column `j` of
    /// `phi_s` (column-major, `ns x ns`) is the `phi_s` of [`Bem::solve`] with `phi_b = 0` and
    /// `q_s = e_j`, from one multi-column substitution (the interface Jacobian: a loop of single
    /// solves cost about ten times as much).
    pub fn structure_response(&mut self, phi_s: &mut [f64]) {
        let slot = &self.slots[self.cur];
        assert!(
            matches!(slot.state, SlotState::Factored { .. }),
            "Bem::structure_response before factor"
        );
        let (nb, ns, nt) = (self.nb, self.ns, self.nb + self.ns);
        assert_eq!(phi_s.len(), ns * ns, "phi_s is ns x ns");
        // The right-hand sides -G[:, nb + j], column-major.
        let mut rhs = Mat::<f64>::from_fn(nt, ns, |i, j| -slot.g[i * nt + nb + j]);
        substitute(slot, rhs.as_mut(), &mut self.scratch);
        self.stats.solves += ns as u64;
        for j in 0..ns {
            for i in 0..ns {
                phi_s[j * ns + i] = rhs[(nb + i, j)];
            }
        }
    }
}

/// Solve with a factored slot's LU in place, column by column of `rhs` (`nt` rows).
fn substitute(slot: &Slot, rhs: MatMut<'_, f64>, scratch: &mut MemBuffer) {
    let nt = slot.perm.len();
    let lu_ref = MatRef::from_column_major_slice(&slot.lu, nt, nt);
    let perm = PermRef::new_checked(&slot.perm, &slot.perm_inv, nt);
    lu_solve::solve_in_place(lu_ref, lu_ref, perm, rhs, Par::Seq, MemStack::new(scratch));
}

#[cfg(test)]
mod tests;
