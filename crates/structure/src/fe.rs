//! The axisymmetric finite-element structure model (docs/PHYSICS.md, "The structure").

use crate::element::{self, Integration};
use crate::error::{invalid, StructureError};
use crate::material::Material;
use crate::mesh::Mesh;
use crate::newmark::{Integrator, IntegratorParams, IntegratorStats};
use crate::skyline::{reverse_cuthill_mckee, Skyline};
use crate::{StructureSolver, StructureState};

const NONE: usize = usize::MAX;

/// Parameters of [`FeModel`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FeParams {
    /// Element stiffness integration (default [`Integration::Full`], the report's).
    pub integration: Integration,
    /// Time integrator (default Newmark average acceleration, cache of 4 step sizes).
    pub integrator: IntegratorParams,
}

/// Axisymmetric FE model: assembled K and M (per radian) on free equations in reverse
/// Cuthill-McKee order, consistent pressure-load operator, interface normals, time integrator.
///
/// State vectors (`StructureState::u/v/a`) are indexed by free equation; use
/// [`FeModel::nodal_displacement`] to get per-node values.
#[derive(Debug, Clone)]
pub struct FeModel {
    mesh: Mesh,
    materials: Vec<Material>,
    eq: Vec<usize>,
    n_eq: usize,
    integ: Integrator,
    /// (equation, wetted index, coefficient): f[eq] += coef * p[wetted index]
    load: Vec<(usize, usize, f64)>,
    normals: Vec<[f64; 2]>,
    wet_r: Vec<f64>,
    wet_z: Vec<f64>,
    wet_area: Vec<f64>,
    node_mass: Vec<f64>,
    f0: Vec<f64>,
    f1: Vec<f64>,
    /// Scratch of [`StructureSolver::velocity_response`] (a Jacobian asks for it per column).
    df: Vec<f64>,
    vertical_mode_free: bool,
}

impl FeModel {
    /// Assemble the model. Validates materials (`materials[g].e` etc.) and the mesh (inverted
    /// elements, axis constraints, wetted edges).
    pub fn new(
        mesh: Mesh,
        materials: Vec<Material>,
        params: FeParams,
    ) -> Result<Self, StructureError> {
        for (g, m) in materials.iter().enumerate() {
            m.validate(&format!("materials[{g}]"))?;
        }
        mesh.validate(materials.len())?;
        let nn = mesh.n_nodes();
        // node graph -> RCM -> equation numbers
        let mut adj = vec![Vec::new(); nn];
        for c in &mesh.elements {
            for &a in c {
                for &b in c {
                    if a != b {
                        adj[a].push(b);
                    }
                }
            }
        }
        for l in adj.iter_mut() {
            l.sort_unstable();
            l.dedup();
        }
        let order = reverse_cuthill_mckee(&adj);
        let mut eq = vec![NONE; 2 * nn];
        let mut n_eq = 0;
        for &v in &order {
            if !mesh.fix_r[v] {
                eq[2 * v] = n_eq;
                n_eq += 1;
            }
            if !mesh.fix_z[v] {
                eq[2 * v + 1] = n_eq;
                n_eq += 1;
            }
        }
        if n_eq == 0 {
            return Err(StructureError::InvalidMesh(
                "every degree of freedom is constrained".into(),
            ));
        }
        let dofs = |c: &[usize; 4]| -> [usize; 8] {
            let mut d = [NONE; 8];
            for a in 0..4 {
                d[2 * a] = eq[2 * c[a]];
                d[2 * a + 1] = eq[2 * c[a] + 1];
            }
            d
        };
        let pattern = mesh.elements.iter().flat_map(|c| {
            let d = dofs(c);
            (0..8).flat_map(move |i| (0..8).map(move |j| (d[i], d[j])))
        });
        let pattern: Vec<(usize, usize)> =
            pattern.filter(|&(i, j)| i != NONE && j != NONE).collect();
        let mut k = Skyline::from_pattern(n_eq, pattern.iter().copied());
        let mut m = k.clone();
        let mut node_mass = vec![0.0; nn];
        for (e, c) in mesh.elements.iter().enumerate() {
            let x = mesh.element_coords(e);
            let mat = &materials[mesh.group[e]];
            let ke = element::stiffness(&x, mat, params.integration);
            let me = element::mass(&x, mat.rho);
            let d = dofs(c);
            for a in 0..4 {
                node_mass[c[a]] += (0..4).map(|b| me[(2 * a, 2 * b)]).sum::<f64>();
            }
            for i in 0..8 {
                if d[i] == NONE {
                    continue;
                }
                for j in i..8 {
                    if d[j] == NONE {
                        continue;
                    }
                    // add each unordered pair once; diagonal of the element once
                    let (kv, mv) = (ke[(i, j)], me[(i, j)]);
                    if d[i] == d[j] && i != j {
                        k.add(d[i], d[j], 2.0 * kv);
                        m.add(d[i], d[j], 2.0 * mv);
                    } else {
                        k.add(d[i], d[j], kv);
                        m.add(d[i], d[j], mv);
                    }
                }
            }
        }
        // consistent pressure load, linear p and r along each wetted edge
        let nw = mesh.wetted.len();
        let mut load = Vec::new();
        let mut wet_area = vec![0.0; nw];
        let edge_normals = mesh.edge_normals();
        for kk in 0..nw - 1 {
            let (a, b) = (mesh.wetted[kk], mesh.wetted[kk + 1]);
            let (ra, rb) = (mesh.r[a], mesh.r[b]);
            let len = (rb - ra).hypot(mesh.z[b] - mesh.z[a]);
            let n = edge_normals[kk];
            // integral N_a N_j r ds for j = a, b
            let caa = len * (ra / 4.0 + rb / 12.0);
            let cab = len * (ra + rb) / 12.0;
            let cbb = len * (rb / 4.0 + ra / 12.0);
            wet_area[kk] += caa + cab;
            wet_area[kk + 1] += cbb + cab;
            for (node, wi, c) in [
                (a, kk, caa),
                (a, kk + 1, cab),
                (b, kk, cab),
                (b, kk + 1, cbb),
            ] {
                for comp in 0..2 {
                    let e = eq[2 * node + comp];
                    if e != NONE && n[comp] != 0.0 {
                        // pressure pushes along the inward normal
                        load.push((e, wi, -n[comp] * c));
                    }
                }
            }
        }
        let normals = mesh.node_normals();
        let wet_r = mesh.wetted.iter().map(|&v| mesh.r[v]).collect();
        let wet_z = mesh.wetted.iter().map(|&v| mesh.z[v]).collect();
        let vertical_mode_free = !mesh.fix_z.iter().any(|&f| f);
        let integ = Integrator::new(k, m, &params.integrator)?;
        Ok(Self {
            mesh,
            materials,
            eq,
            n_eq,
            integ,
            load,
            normals,
            wet_r,
            wet_z,
            wet_area,
            node_mass,
            f0: vec![0.0; n_eq],
            f1: vec![0.0; n_eq],
            df: vec![0.0; n_eq],
            vertical_mode_free,
        })
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// The materials.
    pub fn materials(&self) -> &[Material] {
        &self.materials
    }

    /// Number of free equations.
    pub fn n_eq(&self) -> usize {
        self.n_eq
    }

    /// Equation of node `node`, component `comp` (0: r, 1: z); None when constrained.
    pub fn eq_of(&self, node: usize, comp: usize) -> Option<usize> {
        let e = self.eq[2 * node + comp];
        (e != NONE).then_some(e)
    }

    /// Global stiffness (per radian, free equations).
    pub fn stiffness(&self) -> &Skyline {
        self.integ.k()
    }

    /// Global consistent mass (per radian, free equations).
    pub fn mass(&self) -> &Skyline {
        self.integ.m()
    }

    /// Integrator counters (steps, factorisations).
    pub fn integrator_stats(&self) -> IntegratorStats {
        self.integ.stats()
    }

    /// Outward unit normals at the wetted nodes.
    pub fn normals(&self) -> &[[f64; 2]] {
        &self.normals
    }

    /// Total mass per radian (sum of the lumped nodal masses, constrained nodes included).
    pub fn total_mass_per_radian(&self) -> f64 {
        self.node_mass.iter().sum()
    }

    /// Whether the rigid vertical mode is unconstrained (no node has u_z fixed).
    pub fn vertical_mode_free(&self) -> bool {
        self.vertical_mode_free
    }

    /// Consistent nodal load vector (free equations) of absolute pressures `p` at the wetted nodes.
    pub fn load_vector(&self, p: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|v| *v = 0.0);
        for &(e, w, c) in &self.load {
            out[e] += c * p[w];
        }
    }

    /// Per-node displacement `[u_r, u_z]` of an equation-space vector.
    pub fn nodal_displacement(&self, u: &[f64]) -> Vec<[f64; 2]> {
        (0..self.mesh.n_nodes())
            .map(|v| {
                let g = |c: usize| self.eq_of(v, c).map_or(0.0, |e| u[e]);
                [g(0), g(1)]
            })
            .collect()
    }

    /// Static displacement under wetted-node pressures `p` (`K u = f(p)`). When the rigid vertical
    /// mode is free the load must be self-equilibrated: the mode is constrained at one node for the
    /// solve only, and the rigid shift is removed afterwards so that `e_z^T M u = 0`.
    pub fn static_response(&self, p: &[f64]) -> Result<Vec<f64>, StructureError> {
        check_len("p", p.len(), self.wet_r.len())?;
        let mut f = vec![0.0; self.n_eq];
        self.load_vector(p, &mut f);
        let mut k = self.integ.k().clone();
        let mut pinned = None;
        if self.vertical_mode_free {
            let q = (0..self.mesh.n_nodes())
                .find_map(|v| self.eq_of(v, 1))
                .expect("vertical dofs exist");
            k.constrain(q);
            f[q] = 0.0;
            pinned = Some(q);
        }
        k.factor_ldlt(true, "static stiffness")?;
        k.solve_in_place(&mut f);
        if pinned.is_some() {
            let mut ez = vec![0.0; self.n_eq];
            for v in 0..self.mesh.n_nodes() {
                if let Some(e) = self.eq_of(v, 1) {
                    ez[e] = 1.0;
                }
            }
            let mut mez = vec![0.0; self.n_eq];
            self.integ.m().matvec(&ez, &mut mez);
            let c = dot(&mez, &f) / dot(&mez, &ez);
            for (fi, ei) in f.iter_mut().zip(&ez) {
                *fi -= c * ei;
            }
        }
        Ok(f)
    }
}

pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

pub(crate) fn check_len(
    name: &'static str,
    got: usize,
    expected: usize,
) -> Result<(), StructureError> {
    if got != expected {
        return Err(StructureError::LengthMismatch {
            name,
            got,
            expected,
        });
    }
    Ok(())
}

pub(crate) fn check_finite(name: &'static str, x: &[f64]) -> Result<(), StructureError> {
    if x.iter().any(|v| !v.is_finite()) {
        return Err(StructureError::NonFinite(name));
    }
    Ok(())
}

impl StructureSolver for FeModel {
    fn n_interface(&self) -> usize {
        self.wet_r.len()
    }

    fn interface_nodes(&self) -> (&[f64], &[f64]) {
        (&self.wet_r, &self.wet_z)
    }

    /// Mass per area behind each wetted node: the lumped mass of the node column through the
    /// thickness over the wetted area of the node (`integral N_i r ds`). Without `columns` in the
    /// mesh only the wetted node's own lumped mass is used.
    fn interface_mass_per_area(&self) -> Vec<f64> {
        (0..self.wet_r.len())
            .map(|j| {
                let m: f64 = match &self.mesh.columns {
                    Some(cols) => cols[j].iter().map(|&v| self.node_mass[v]).sum(),
                    None => self.node_mass[self.mesh.wetted[j]],
                };
                m / self.wet_area[j]
            })
            .collect()
    }

    fn initial_state(&mut self, p_inf: f64) -> Result<StructureState, StructureError> {
        if !p_inf.is_finite() {
            return Err(invalid("p_inf", p_inf, "finite"));
        }
        let p = vec![p_inf; self.wet_r.len()];
        let u = self.static_response(&p)?;
        Ok(StructureState {
            t: 0.0,
            u,
            v: vec![0.0; self.n_eq],
            a: vec![0.0; self.n_eq],
        })
    }

    fn suddenly_loaded_state(&mut self, p_inf: f64) -> Result<StructureState, StructureError> {
        if !p_inf.is_finite() {
            return Err(invalid("p_inf", p_inf, "finite"));
        }
        let p = vec![p_inf; self.wet_r.len()];
        let mut a = vec![0.0; self.n_eq];
        self.load_vector(&p, &mut a);
        // consistent mass: positive definite, factored once for this start only
        let mut m = self.integ.m().clone();
        m.factor_ldlt(true, "mass (sudden preload)")?;
        m.solve_in_place(&mut a);
        Ok(StructureState {
            t: 0.0,
            u: vec![0.0; self.n_eq],
            v: vec![0.0; self.n_eq],
            a,
        })
    }

    fn step(
        &mut self,
        state: &mut StructureState,
        dt: f64,
        p_start: &[f64],
        p_end: &[f64],
    ) -> Result<(), StructureError> {
        let nw = self.wet_r.len();
        check_len("p_start", p_start.len(), nw)?;
        check_len("p_end", p_end.len(), nw)?;
        check_len("state.u", state.u.len(), self.n_eq)?;
        check_len("state.v", state.v.len(), self.n_eq)?;
        check_len("state.a", state.a.len(), self.n_eq)?;
        check_finite("p_start", p_start)?;
        check_finite("p_end", p_end)?;
        let mut f0 = std::mem::take(&mut self.f0);
        let mut f1 = std::mem::take(&mut self.f1);
        // plain Newmark (af = 0) does not use the start load
        if self.integ.coefficients().1 != 0.0 {
            self.load_vector(p_start, &mut f0);
        }
        self.load_vector(p_end, &mut f1);
        let r = self
            .integ
            .step(&mut state.u, &mut state.v, &mut state.a, &f0, &f1, dt);
        self.f0 = f0;
        self.f1 = f1;
        r?;
        state.t += dt;
        Ok(())
    }

    fn velocity_response(
        &mut self,
        dt: f64,
        dp_end: &[f64],
        out: &mut [f64],
    ) -> Result<(), StructureError> {
        check_len("dp_end", dp_end.len(), self.wet_r.len())?;
        check_finite("dp_end", dp_end)?;
        let mut df = std::mem::take(&mut self.df);
        df.resize(self.n_eq, 0.0);
        self.load_vector(dp_end, &mut df);
        let solved = self.integ.velocity_response(dt, &mut df);
        if solved.is_ok() {
            self.project(&df, out);
        }
        self.df = df;
        solved
    }

    /// All unit pressures in one solve of `n` right-hand sides (`Integrator::velocity_responses`):
    /// each column the bits of its own [`StructureSolver::velocity_response`] (a unit load's
    /// vector is its coefficients, `c * 1.0`).
    fn velocity_response_matrix(&mut self, dt: f64, out: &mut [f64]) -> Result<(), StructureError> {
        let n = self.wet_r.len();
        check_len("out", out.len(), n * n)?;
        // rows padded to a multiple of 4 (zero loads, zero responses) for the solve's blocks
        let k = n.div_ceil(4) * 4;
        let mut f = vec![0.0; self.n_eq * k];
        for &(e, w, c) in &self.load {
            f[e * k + w] += c;
        }
        self.integ.velocity_responses(dt, &mut f, k)?;
        for (j, &v) in self.mesh.wetted.iter().enumerate() {
            let [e0, e1] = [self.eq[2 * v], self.eq[2 * v + 1]];
            let [n0, n1] = self.normals[j];
            for col in 0..n {
                let g = |e: usize| if e == NONE { 0.0 } else { f[e * k + col] };
                out[col * n + j] = n0 * g(e0) + n1 * g(e1);
            }
        }
        Ok(())
    }

    fn normal_velocity(&self, state: &StructureState, out: &mut [f64]) {
        self.project(&state.v, out);
    }

    fn normal_displacement(&self, state: &StructureState, out: &mut [f64]) {
        self.project(&state.u, out);
    }

    /// Per radian: `(u^T K u / 2, v^T M v / 2)` with the total displacement (preload included).
    fn energies(&self, state: &StructureState) -> (f64, f64) {
        (
            0.5 * self.integ.k().quad_form(&state.u),
            0.5 * self.integ.m().quad_form(&state.v),
        )
    }

    fn dt_next(&self, _state: &StructureState) -> Option<f64> {
        None
    }
}

impl FeModel {
    fn project(&self, x: &[f64], out: &mut [f64]) {
        for (j, &v) in self.mesh.wetted.iter().enumerate() {
            let g = |c: usize| {
                let e = self.eq[2 * v + c];
                if e == NONE {
                    0.0
                } else {
                    x[e]
                }
            };
            out[j] = self.normals[j][0] * g(0) + self.normals[j][1] * g(1);
        }
    }
}
