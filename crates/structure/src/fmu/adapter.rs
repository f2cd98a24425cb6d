//! [`StructureAdapter`]: the model behind the FMU interface and its FMU state ([`FmuState`]).

use super::*;
use fmi2_slave::adapter::{check_array, first_non_finite};
use std::cell::OnceCell;

/// The structure model of kind `K` behind the FMU interface (the model-specific part of
/// [`FeStructureFmu`] and [`MembraneFmu`]).
pub struct StructureAdapter<K> {
    cfg: Arc<StructureConfig<K>>,
    tun: Tunables,
    /// The parameter values the solver was built with.
    built_with: Tunables,
    solver: Solver,
    st: FmuState,
    initialised: bool,
    r_if: Vec<f64>,
    z_if: Vec<f64>,
    m_if: Vec<f64>,
    preload_north: f64,
    /// Degrees of freedom of the solver's state (known once a state was computed).
    dofs: Option<usize>,
    vn: Vec<f64>,
    un: Vec<f64>,
    /// Von Mises stress per element and nodal displacements (finite elements only).
    vm: Vec<f64>,
    ur: Vec<f64>,
    uz: Vec<f64>,
    /// The strain and kinetic energy of the state (each times 2 pi), computed at the first read
    /// after the state changed ([`StructureAdapter::refresh_outputs`] empties it): a host that
    /// reads both outputs, and the runtime's check of every output, cost one evaluation a step.
    energies: OnceCell<(f64, f64)>,
    /// The size of the last communication step, for its derivative (the response to the load
    /// does not depend on the start). `None` after a restore or initialisation.
    last_step: Option<f64>,
    /// The step's response `dvn / dp` as matrices per step size ([`Responses`]).
    responses: Responses,
}

/// `dvn / dp` of a step is linear and depends on the solver and the step size alone (the
/// factored effective matrix of that size), not on the state or the start: a host that asks for
/// it at many steps of one size (bubble-cosim's Jacobian coupling asks for all `n` columns at
/// every step that iterates) is answered from the `n x n` matrix of that size, made once,
/// instead of a solve per request.
///
/// The matrix of a size is made at the request after the first [`Responses::SOLVES`] at that
/// size (`StructureSolver::velocity_response_matrix`: one solve of the `n` unit loads at once,
/// each column the bits of its own solve): a host that asks no more than that at a size never
/// pays for a matrix; one that asks all `n` columns at a size once pays `SOLVES` solves and the
/// matrix (about 25 solves' worth for compliant_sphere's structure instead of 61), and one that
/// asks `SOLVES + 1` at a size once pays the most over its solves (about 3.6x there). At most
/// [`Responses::KEPT`] matrices are kept (the most recently used), and none for more than
/// [`Responses::MAX_N`] interface nodes (memory `KEPT * MAX_N^2 * 8` bytes at most); the
/// requests are counted for the last [`Responses::COUNTED`] sizes. Emptied whenever the solver
/// is rebuilt (a parameter change, a restore of a state with other parameters, a re-initialisation;
/// fmi2Reset makes a new adapter); a restore with the same solver keeps it, since the response
/// does not depend on the state.
#[derive(Debug, Default)]
pub(super) struct Responses {
    /// Requests answered by a solve per step size (its bits), the newest last.
    asked: Vec<(u64, usize)>,
    /// The matrices, column-major `n x n` (column `j` the response to `p[j] = 1`), by step size
    /// (its bits), the most recently used last.
    kept: Vec<(u64, Vec<f64>)>,
}

impl Responses {
    const KEPT: usize = 4;
    /// Single solves at one size before its matrix is made: the matrix of compliant_sphere's
    /// structure (61 interface nodes, 240 equations) costs about 19 single solves (0.96e6
    /// instructions against 0.05e6, callgrind, docs/PERFORMANCE.md); the Jacobian coupling asks
    /// all 61 columns at a size, most sizes once.
    pub(super) const SOLVES: usize = 6;
    const COUNTED: usize = 8;
    const MAX_N: usize = 1024;

    /// The matrix of step size `bits`, made now (`make` fills it, column-major `n x n`) if the
    /// requests at that size have reached [`Responses::SOLVES`]; `None`: answer this request by
    /// a solve.
    fn matrix(
        &mut self,
        bits: u64,
        n: usize,
        make: impl FnOnce(&mut [f64]) -> Result<(), ModelError>,
    ) -> Result<Option<&[f64]>, ModelError> {
        if let Some(k) = self.kept.iter().position(|(b, _)| *b == bits) {
            let m = self.kept.remove(k);
            self.kept.push(m);
        } else {
            let k = match self.asked.iter().position(|(b, _)| *b == bits) {
                Some(k) => k,
                None => {
                    if self.asked.len() == Self::COUNTED {
                        self.asked.remove(0);
                    }
                    self.asked.push((bits, 0));
                    self.asked.len() - 1
                }
            };
            if self.asked[k].1 < Self::SOLVES.min(n) || n > Self::MAX_N {
                self.asked[k].1 += 1;
                return Ok(None);
            }
            self.asked.remove(k);
            let mut m = if self.kept.len() == Self::KEPT {
                self.kept.remove(0).1
            } else {
                Vec::new()
            };
            m.resize(n * n, 0.0);
            make(&mut m)?;
            self.kept.push((bits, m));
            super::RESPONSE_COUNTS.with(|c| c.set((c.get().0 + 1, c.get().1)));
        }
        super::RESPONSE_COUNTS.with(|c| c.set((c.get().0, c.get().1 + 1)));
        Ok(self.kept.last().map(|(_, m)| m.as_slice()))
    }
}

/// FMU state: the structural state plus the inputs as set.
#[derive(Debug, Clone)]
pub struct FmuState {
    t: f64,
    s: Option<StructureState>,
    p_in: Vec<f64>,
    p_prev: Vec<f64>,
}

impl AdapterState for FmuState {
    fn time(&self) -> f64 {
        self.t
    }
}

impl Encode for FmuState {
    fn encode(&self, w: &mut Writer) {
        w.f64(self.t).put(&self.p_in).put(&self.p_prev);
        match &self.s {
            None => w.u8(0),
            Some(s) => w.u8(1).f64(s.t).put(&s.u).put(&s.v).put(&s.a),
        };
    }
}

impl Decode for FmuState {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        let t = r.f64()?;
        let (p_in, p_prev) = (r.get()?, r.get()?);
        let s = match r.u8()? {
            0 => None,
            1 => Some(StructureState {
                t: r.f64()?,
                u: r.get()?,
                v: r.get()?,
                a: r.get()?,
            }),
            b => return Err(format!("bad structure state tag {b}")),
        };
        Ok(FmuState { t, s, p_in, p_prev })
    }
}

/// The ambient pressure rule of every FMU (the fluid's `p_inf` rule): > 0 and finite.
fn check_ambient(p_inf: f64) -> Result<(), ModelError> {
    if p_inf.is_finite() && p_inf > 0.0 {
        Ok(())
    } else {
        Err(ModelError::new(format!(
            "p_inf = {p_inf}: must be > 0 and finite (the ambient pressure)"
        )))
    }
}

impl<K: StructureKind> StructureAdapter<K> {
    fn take_interface(&mut self) {
        let s = self.solver.get();
        let (r, z) = s.interface_nodes();
        self.r_if = r.to_vec();
        self.z_if = z.to_vec();
        self.m_if = s.interface_mass_per_area();
    }

    fn refresh_outputs(&mut self) {
        self.energies.take();
        if let Some(st) = &self.st.s {
            self.solver.get().normal_velocity(st, &mut self.vn);
            self.solver.get().normal_displacement(st, &mut self.un);
            if let Solver::Fe(m) = &self.solver {
                if self.vm.len() == m.mesh().elements.len() {
                    m.von_mises_into(&st.u, &mut self.vm);
                }
                if self.ur.len() == m.mesh().n_nodes() {
                    // in place (no allocation per step)
                    for k in 0..self.ur.len() {
                        let u = |c: usize| m.eq_of(k, c).map_or(0.0, |e| st.u[e]);
                        (self.ur[k], self.uz[k]) = (u(0), u(1));
                    }
                }
            }
        }
    }

    fn scalar_output(&self, o: StructureOutput) -> f64 {
        let n = self.cfg.n_if;
        let energies = || {
            *self.energies.get_or_init(|| match &self.st.s {
                Some(st) => {
                    let (e, k) = self.solver.get().energies(st);
                    (
                        2.0 * std::f64::consts::PI * e,
                        2.0 * std::f64::consts::PI * k,
                    )
                }
                None => (0.0, 0.0),
            })
        };
        match o {
            StructureOutput::VnNorth => self.vn[0],
            StructureOutput::UnNorth => self.un[0],
            StructureOutput::VnSouth => self.vn[n - 1],
            StructureOutput::UnSouth => self.un[n - 1],
            StructureOutput::StrainEnergy => energies().0,
            StructureOutput::KineticEnergy => energies().1,
            StructureOutput::DtNext => match &self.st.s {
                Some(st) => self.solver.get().dt_next(st).unwrap_or(0.0),
                None => 0.0,
            },
            StructureOutput::UnPreloadNorth => self.preload_north,
        }
    }

    /// Number of interface nodes.
    pub fn n_interface(&self) -> usize {
        self.cfg.n_if
    }
}

impl<K: StructureKind> Adapter for StructureAdapter<K> {
    // 3: inside the export layer's WithParameters (the parameters before the state)
    const STATE_FORMAT_VERSION: u32 = 3;
    const IDENTIFIER: &'static str = K::IDENTIFIER;
    type State = FmuState;
    type Config = StructureConfig<K>;

    fn check_state(&self, s: &FmuState) -> Result<(), String> {
        let n = self.cfg.n_if;
        check_array("t", &[s.t], 1)?;
        check_array("p", &s.p_in, n)?;
        check_array("p_prev", &s.p_prev, n)?;
        if let Some(st) = &s.s {
            let dofs = self.dofs.unwrap_or(st.u.len());
            check_array("the structure's t", &[st.t], 1)?;
            check_array("u", &st.u, dofs)?;
            check_array("v", &st.v, dofs)?;
            check_array("a", &st.a, dofs)?;
        }
        Ok(())
    }

    /// Restore; a fresh instance (or one whose parameters the state changed) first does what
    /// fmi2ExitInitializationMode does: build the solver with the state's parameters and its
    /// static preload (which also sets the solver's reference pressure).
    fn restore(&mut self, s: &FmuState) -> Result<(), ModelError> {
        if s.s.is_some() && (!self.initialised || self.tun != self.built_with) {
            check_ambient(self.tun.p_inf)?;
            self.cfg.check_tunables(&self.tun)?;
            let mut rebuilt = if self.tun != self.built_with {
                Some(self.cfg.build(&self.tun)?)
            } else {
                None
            };
            let solver = match &mut rebuilt {
                Some(r) => r,
                None => &mut self.solver,
            };
            let st0 = solver
                .get_mut()
                .initial_state(self.tun.p_inf)
                .map_err(err)?;
            let dofs = st0.u.len();
            if let Some(st) = &s.s {
                if st.u.len() != dofs {
                    return Err(ModelError::new(format!(
                        "the state has {} degrees of freedom, this structure {dofs}",
                        st.u.len()
                    )));
                }
            }
            let mut un = vec![0.0; self.cfg.n_if];
            solver.get().normal_displacement(&st0, &mut un);
            if let Some(r) = rebuilt {
                self.solver = r;
                self.responses = Responses::default();
                self.built_with = self.tun.clone();
                self.take_interface();
            }
            self.initialised = true;
            self.dofs = Some(dofs);
            self.preload_north = un[0];
        }
        self.st.clone_from(s);
        self.last_step = None;
        self.refresh_outputs();
        Ok(())
    }

    fn non_finite(&self) -> Option<String> {
        let st = self.st.s.as_ref()?;
        first_non_finite([
            ("u", st.u.as_slice()),
            ("v", st.v.as_slice()),
            ("a", st.a.as_slice()),
            ("vn", self.vn.as_slice()),
            ("un", self.un.as_slice()),
        ])
    }

    fn state(&self) -> &FmuState {
        &self.st
    }

    fn configure(resources: Option<&Path>) -> Result<StructureConfig<K>, ModelError> {
        configure_from_resources(resources)
    }

    /// A new instance; builds the solver from the start values.
    fn new(cfg: &Arc<StructureConfig<K>>) -> Result<Self, ModelError> {
        let tun = cfg.start.clone();
        let solver = cfg.build(&tun)?;
        let n = cfg.n_if;
        let p_inf = tun.p_inf;
        let mut fmu = StructureAdapter {
            built_with: tun.clone(),
            tun,
            solver,
            st: FmuState {
                t: 0.0,
                s: None,
                p_in: vec![p_inf; n],
                p_prev: vec![p_inf; n],
            },
            initialised: false,
            r_if: Vec::new(),
            z_if: Vec::new(),
            m_if: Vec::new(),
            preload_north: 0.0,
            dofs: None,
            vn: vec![0.0; n],
            un: vec![0.0; n],
            vm: vec![0.0; cfg.n_elem],
            ur: vec![0.0; cfg.n_nodes],
            uz: vec![0.0; cfg.n_nodes],
            energies: OnceCell::new(),
            last_step: None,
            responses: Responses::default(),
            cfg: cfg.clone(),
        };
        fmu.take_interface();
        Ok(fmu)
    }

    fn real(&self, key: Var, i: usize) -> Option<f64> {
        Some(match key {
            Var::Param(p) => self.tun.get(p)?,
            Var::P => self.st.p_in[i],
            Var::Vn => self.vn[i],
            Var::Un => self.un[i],
            Var::Out(o) => self.scalar_output(o),
            Var::RIf => self.r_if[i],
            Var::ZIf => self.z_if[i],
            Var::MIf => self.m_if[i],
            Var::VonMises => self.vm[i],
            Var::Ur => self.ur[i],
            Var::Uz => self.uz[i],
        })
    }

    fn set_real(&mut self, key: Var, i: usize, value: f64) -> Result<bool, ModelError> {
        let slot = match key {
            Var::Param(p) => self.tun.slot(p),
            Var::P => Some(&mut self.st.p_in[i]),
            _ => None,
        };
        Ok(slot.map(|x| *x = value).is_some())
    }

    /// `dvn / dp` of the last communication step: the step is linear in its end load (Newmark
    /// and generalised-alpha on a linear model), so the derivative is the response to the load
    /// of `dv` alone, one solve with the step's factors (`StructureSolver::velocity_response`):
    /// exact. Repeated at one step size, from the response matrix of that size (`Responses`):
    /// a unit seed (`dv = [1.0]`) is then the matrix's column, the same bits as its solve; a seed
    /// of several knowns the sum of their columns, equal to the solve to round-off.
    fn directional_derivative(
        &mut self,
        unknowns: &[(Var, usize)],
        knowns: &[(Var, usize)],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ModelError> {
        fmi2_slave::check_derivative_pair(unknowns, knowns, (Var::Vn, "vn"), (Var::P, "p"))?;
        let Some(h) = self.last_step else {
            return Err(ModelError::new(
                "no communication step since initialisation or the last fmi2SetFMUstate: nothing to linearise",
            ));
        };
        let n = self.cfg.n_if;
        let solver = self.solver.get_mut();
        let matrix = self.responses.matrix(h.to_bits(), n, |m| {
            solver.velocity_response_matrix(h, m).map_err(err)
        })?;
        match (matrix, knowns) {
            (Some(m), &[(_, j)]) => {
                let (column, d) = (&m[j * n..(j + 1) * n], dv[0]);
                for (z, &(_, i)) in dz.iter_mut().zip(unknowns) {
                    *z = column[i] * d;
                }
            }
            (Some(m), _) => {
                // the columns of the knowns added, each contiguous
                let mut dvn = vec![0.0; n];
                for (&(_, j), &d) in knowns.iter().zip(dv) {
                    for (x, &c) in dvn.iter_mut().zip(&m[j * n..(j + 1) * n]) {
                        *x += c * d;
                    }
                }
                for (z, &(_, i)) in dz.iter_mut().zip(unknowns) {
                    *z = dvn[i];
                }
            }
            (None, _) => {
                let mut dp = vec![0.0; n];
                for (&(_, j), &d) in knowns.iter().zip(dv) {
                    dp[j] += d;
                }
                let mut dvn = vec![0.0; n];
                solver.velocity_response(h, &dp, &mut dvn).map_err(err)?;
                for (z, &(_, i)) in dz.iter_mut().zip(unknowns) {
                    *z = dvn[i];
                }
            }
        }
        Ok(())
    }

    fn start_at(&mut self, start: f64) {
        self.st.t = start;
    }

    fn initialise(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        check_ambient(self.tun.p_inf)?;
        self.cfg.check_tunables(&self.tun)?;
        // Parameters set since instantiation: rebuild with their values (only then).
        if self.tun != self.built_with || self.initialised {
            self.solver = self.cfg.build(&self.tun)?;
            self.responses = Responses::default();
            self.built_with = self.tun.clone();
            self.take_interface();
        }
        check_ambient(self.tun.p_inf)?;
        self.initialised = true;
        let solver = self.solver.get_mut();
        let mut st = solver.initial_state(self.tun.p_inf).map_err(err)?;
        // the static preload's deflection is an output whichever start the scene asks for
        let mut un = vec![0.0; self.cfg.n_if];
        solver.normal_displacement(&st, &mut un);
        self.preload_north = un[0];
        if self.cfg.preload == scene::Preload::Sudden {
            st = solver.suddenly_loaded_state(self.tun.p_inf).map_err(err)?;
        }
        self.dofs = Some(st.u.len());
        st.t = self.st.t;
        self.st.s = Some(st);
        self.st.p_prev.clone_from(&self.st.p_in);
        self.last_step = None;
        self.refresh_outputs();
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64, _log: &dyn Log) -> Result<StepOutcome, ModelError> {
        let Some(st) = self.st.s.as_mut() else {
            return Err(ModelError::new("not initialised"));
        };
        self.last_step = None;
        // the state changes below, also when the step fails
        self.energies.take();
        self.solver
            .get_mut()
            .step(st, h, &self.st.p_prev, &self.st.p_in)
            .map_err(err)?;
        st.t = t + h;
        self.last_step = Some(h);
        self.st.t = t + h;
        self.st.p_prev.clone_from(&self.st.p_in);
        self.refresh_outputs();
        // A non-finite response is discarded by the export layer (Adapter::non_finite).
        Ok(StepOutcome::Complete)
    }
}
