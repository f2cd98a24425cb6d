//! The validated configuration of one structure FMU: the variable table ([`Var`]), the
//! geometry, the start values, the modelDescription, and the one place a solver is built.

use super::*;
use crate::error::StructureError;

/// Keys of the structure's variable table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Var {
    /// A scalar parameter.
    Param(Param),
    /// Inputs `p[i]`.
    P,
    /// Outputs `vn[i]`.
    Vn,
    /// Outputs `un[i]`.
    Un,
    /// A scalar output.
    Out(StructureOutput),
    /// Calculated parameters `r_if[i]`.
    RIf,
    /// Calculated parameters `z_if[i]`.
    ZIf,
    /// Calculated parameters `m_if[i]`.
    MIf,
    /// Outputs `von_mises[e]` (finite elements only).
    VonMises,
    /// Outputs `u_r[k]` of every mesh node (finite elements only).
    Ur,
    /// Outputs `u_z[k]` of every mesh node (finite elements only).
    Uz,
}

/// What the solver is built from besides the start values, validated against the scene's
/// boundary: the membrane's extent, or a finite-element body's materials and integration rule
/// (its geometry is the configuration's mesh).
#[derive(Debug, Clone)]
pub(super) enum Geometry {
    Membrane {
        radius: f64,
        n: usize,
    },
    LayeredWall {
        /// The material index of each layer, top down (the mesh's element groups).
        layers: Vec<usize>,
        integration: crate::Integration,
    },
    SphericalShell {
        material: usize,
        integration: crate::Integration,
    },
}

/// The validated configuration of one structure FMU: geometry, start values, the interface node
/// count and the variable table. Read once from the scene; instances share it.
#[derive(Debug)]
pub struct StructureConfig<K> {
    pub(super) kind: Kind,
    pub(super) marker: PhantomData<fn() -> K>,
    pub(super) material_names: Vec<String>,
    pub(super) geometry: Geometry,
    /// The finite-element mesh (`None` for the membrane), generated once by [`StructureConfig::new`].
    pub(super) mesh: Option<crate::Mesh>,
    pub(super) start: Tunables,
    /// `structure.preload`: the start under the ambient pressure (static or sudden).
    pub(super) preload: scene::Preload,
    pub(super) n_if: usize,
    /// Mesh nodes and elements (0 for the membrane).
    pub(super) n_nodes: usize,
    pub(super) n_elem: usize,
    /// The fluid density the density rule is relative to ([`super::rules::DENSITY`]).
    pub(super) rho_f: f64,
    pub(super) table: Table<Var>,
    pub(super) description: ModelDescription,
}

impl<K: StructureKind> StructureConfig<K> {
    /// The one conversion and validation of a scene for the structure of kind `K`: every
    /// section's rules (`rules::check`), the geometry, the start values, the
    /// finite-element mesh (generated there once and kept: [`StructureConfig::mesh`]) and the
    /// variable table. A broken rule is a violation at its scene key path.
    pub fn new(sc: &scene::Scene) -> Result<Self, scene::Violation> {
        CONFIG_BUILDS.with(|c| c.set(c.get() + 1));
        let kind = K::KIND;
        let at = |key: &str, valid: String| scene::Violation {
            key: key.into(),
            valid,
        };
        let st = sc.structure.as_ref().ok_or_else(|| {
            at(
                "structure",
                "the scene has no [structure] section (rigid boundary or free field)".into(),
            )
        })?;
        let checked = super::rules::check(sc, st)?;
        let material_names: Vec<String> = st.materials.keys().cloned().collect();
        let mut materials = Vec::new();
        if kind == Kind::Fe {
            for ((name, m), rho) in st.materials.iter().zip(&checked.densities) {
                let rho = rho.ok_or_else(|| {
                    at(
                        &format!("structure.materials.{name}.density"),
                        format!("material {name} has no density"),
                    )
                })?;
                materials.push([rho, m.youngs_modulus, m.poisson_ratio]);
            }
        }
        let index = |name: &str| {
            material_names
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| {
                    at(
                        "structure.materials",
                        format!("material {name}: not defined"),
                    )
                })
        };
        let (membrane, geometry, mesh) = match kind {
            Kind::Membrane => {
                let m = st.membrane.as_ref().ok_or_else(|| {
                    at(
                        "structure.model",
                        "structure.model = membrane needs a [structure.membrane] section".into(),
                    )
                })?;
                let radius = match sc.boundary {
                    scene::Boundary::CompliantPatch { patch_radius, .. } => patch_radius,
                    _ => {
                        return Err(at(
                            "boundary.kind",
                            "the membrane model needs boundary.kind = compliant_patch".into(),
                        ))
                    }
                };
                let g = Geometry::Membrane {
                    radius,
                    n: sc.boundary.panels(),
                };
                (
                    Some([m.mass_per_area, m.stiffness_per_area, m.tension]),
                    g,
                    None,
                )
            }
            Kind::Fe => {
                let fe = st.fe.as_ref().ok_or_else(|| {
                    at(
                        "structure.model",
                        "structure.model = fe needs a [structure.fe] section".into(),
                    )
                })?;
                let integration = match fe.integration() {
                    scene::Integration::Full => crate::Integration::Full,
                    scene::Integration::Selective => crate::Integration::SelectiveReduced,
                    scene::Integration::Bbar => crate::Integration::BBar,
                };
                let g = match (fe, &sc.boundary) {
                    (
                        scene::Fe::LayeredWall { layers, .. },
                        scene::Boundary::CompliantPatch { .. },
                    ) => Geometry::LayeredWall {
                        layers: layers.iter().map(|l| index(&l.material)).collect::<Result<
                            _,
                            scene::Violation,
                        >>(
                        )?,
                        integration,
                    },
                    (scene::Fe::LayeredWall { .. }, _) => {
                        return Err(at(
                            "boundary.kind",
                            "a layered wall needs boundary.kind = compliant_patch".into(),
                        ))
                    }
                    (
                        scene::Fe::SphericalShell { material, .. },
                        scene::Boundary::CompliantSphere { .. },
                    ) => Geometry::SphericalShell {
                        material: index(material)?,
                        integration,
                    },
                    (scene::Fe::SphericalShell { .. }, _) => {
                        return Err(at(
                            "boundary.kind",
                            "a spherical shell needs boundary.kind = compliant_sphere".into(),
                        ))
                    }
                };
                let mesh = checked
                    .mesh
                    .ok_or_else(|| at("structure.fe", "no mesh for this boundary".into()))?;
                (None, g, Some(mesh))
            }
        };
        let scheme = scheme_of(&st.newmark);
        let start = Tunables {
            p_inf: sc.fluid.p_inf,
            materials,
            membrane,
            scheme,
        };
        let (n_if, n_nodes, n_elem) = match (&geometry, &mesh) {
            (Geometry::Membrane { n, .. }, _) => (n + 1, 0, 0),
            (_, Some(m)) => (m.wetted.len(), m.n_nodes(), m.elements.len()),
            (_, None) => (0, 0, 0),
        };
        let mut cfg = StructureConfig {
            kind,
            marker: PhantomData,
            material_names,
            geometry,
            mesh,
            start,
            preload: st.preload,
            n_if,
            n_nodes,
            n_elem,
            rho_f: sc.fluid.rho,
            table: Table::new(Some("1")),
            description: ModelDescription {
                model_name: format!("{} ({})", kind.model_identifier(), sc.case.name),
                model_identifier: kind.model_identifier().into(),
                description: String::new(),
                generation_tool: format!("bubble-cosim {}", env!("CARGO_PKG_VERSION")),
                version: env!("CARGO_PKG_VERSION").into(),
                can_interpolate_inputs: false,
                provides_directional_derivative: false,
                log_categories: vec![("logStructure".into(), "Structure model messages".into())],
                default_experiment: DefaultExperiment {
                    start_time: 0.0,
                    stop_time: sc.time.t_end,
                    step_size: sc.numerics.dt_max,
                    tolerance: None,
                },
                variables: Vec::new(),
                resources_identity: sc.to_toml_string(),
                sizes: Vec::new(),
            },
        };
        cfg.declare(sc);
        Ok(cfg)
    }

    fn declare(&mut self, sc: &scene::Scene) {
        let (n, t) = (self.n_if, &mut self.table);
        let mut params = vec![(
            Param::PInf,
            "p_inf".to_owned(),
            "ambient pressure: static preload and the pressure at rest",
        )];
        match self.kind {
            Kind::Fe => {
                for (k, name) in self.material_names.iter().enumerate() {
                    params.push((Param::Density(k), format!("{name}.density"), "density"));
                    params.push((
                        Param::Youngs(k),
                        format!("{name}.youngs_modulus"),
                        "Young's modulus",
                    ));
                    params.push((
                        Param::Poisson(k),
                        format!("{name}.poisson_ratio"),
                        "Poisson's ratio",
                    ));
                }
            }
            Kind::Membrane => params.extend([
                (
                    Param::MassPerArea,
                    "mass_per_area".into(),
                    "membrane mass per area m",
                ),
                (
                    Param::StiffnessPerArea,
                    "stiffness_per_area".into(),
                    "spring constant per area K",
                ),
                (
                    Param::Tension,
                    "tension".into(),
                    "membrane tension per length T",
                ),
            ]),
        }
        params.extend([
            (Param::Beta, "newmark.beta".into(), "Newmark beta"),
            (Param::Gamma, "newmark.gamma".into(), "Newmark gamma"),
            (
                Param::RhoInf,
                "newmark.rho_inf".into(),
                "generalised-alpha spectral radius at infinite frequency",
            ),
        ]);
        let mut vr = 0;
        for (p, name, desc) in params {
            if let Some(x) = self.start.get(p) {
                vr += 1;
                t.parameter(Var::Param(p), &name, vr, x, desc);
            }
        }
        t.input_array(
            Var::P,
            "p",
            100_000,
            n,
            sc.fluid.p_inf,
            "absolute fluid pressure at the wetted node (load at the end of the step)",
        );
        t.output_array(
            Var::Vn,
            "vn",
            200_000,
            n,
            "normal velocity, positive into the fluid",
        );
        t.output_array(
            Var::Un,
            "un",
            300_000,
            n,
            "normal displacement (preload included), positive into the fluid",
        );
        StructureOutput::declare(t, 1000, Var::Out);
        t.calculated_array(
            Var::RIf,
            "r_if",
            400_000,
            n,
            "radial coordinate of the wetted node (undisturbed)",
        );
        t.calculated_array(
            Var::ZIf,
            "z_if",
            500_000,
            n,
            "axial coordinate of the wetted node (undisturbed)",
        );
        t.calculated_array(
            Var::MIf,
            "m_if",
            600_000,
            n,
            "mass per unit area behind the wetted node",
        );
        if self.n_elem > 0 {
            t.output_array(
                Var::VonMises,
                "von_mises",
                700_000,
                self.n_elem,
                "von Mises stress at the element's centroid (preload included)",
            );
            t.output_array(
                Var::Ur,
                "u_r",
                800_000,
                self.n_nodes,
                "radial displacement of the mesh node (preload included)",
            );
            t.output_array(
                Var::Uz,
                "u_z",
                900_000,
                self.n_nodes,
                "axial displacement of the mesh node (preload included)",
            );
        }
        let (what, eq) = match self.kind {
            Kind::Fe => (
                "Axisymmetric linear-elastic finite elements (4-node quads, consistent mass, Newmark)",
                "M u'' + K u = R(p)",
            ),
            Kind::Membrane => (
                "Duncan & Zhang spring-backed membrane (finite differences, Newmark)",
                "m w'' + K w - T (1/r)(r w')' = -(p - p_inf)",
            ),
        };
        self.description.description = format!("{what}: {eq}; scene {}", sc.case.name);
        self.description.variables = t.variables();
        // The step is linear in the end-of-step load: d vn / d p exact (adapter.rs).
        self.description.provide_derivatives("vn", "p");
        // FMI 3.0 array variables (fmi2_slave::fmi3): the interface
        self.description.declare_size(
            "n_interface",
            "number of interface nodes (fixed by the embedded scene)",
            self.n_if,
            &["p", "vn", "un", "r_if", "z_if", "m_if"],
        );
    }

    /// The scene's rules ([`super::rules::check`]: the numerics' validate functions and the ranges of
    /// [`super::rules::DENSITY`] and [`super::rules::MODULUS`]) applied to the parameter values
    /// `tun` as a host set them through fmi2SetReal (a host that is not our master skips the
    /// scene's checks); the error names the FMU parameter, its value and the valid range.
    pub(super) fn check_tunables(&self, tun: &Tunables) -> Result<(), ModelError> {
        let (rho_f, p_inf) = (self.rho_f, tun.p_inf);
        let named = |e: StructureError| match e {
            StructureError::InvalidParameter { name, value, valid } => {
                let fmu_name = match name.rsplit_once('.') {
                    Some((mat, "rho")) => format!("{mat}.density"),
                    Some((mat, "e")) => format!("{mat}.youngs_modulus"),
                    Some((mat, "nu")) => format!("{mat}.poisson_ratio"),
                    _ if matches!(name.as_str(), "beta" | "gamma" | "rho_inf") => {
                        format!("newmark.{name}")
                    }
                    _ => name,
                };
                ModelError::new(format!(
                    "parameter {fmu_name} = {value:e}: must be {valid} (rho_f = {rho_f}, p_inf = {p_inf})"
                ))
            }
            other => ModelError::new(other.to_string()),
        };
        for (k, &[rho, e, nu]) in tun.materials.iter().enumerate() {
            let name = self
                .material_names
                .get(k)
                .map_or("material", String::as_str);
            let m = Material { rho, e, nu };
            m.validate(name)
                .and_then(|()| material_ranges(name, &m, true, rho_f, p_inf))
                .map_err(named)?;
        }
        if let Geometry::LayeredWall { layers, .. } = &self.geometry {
            let moduli: Vec<f64> = layers
                .iter()
                .filter_map(|&k| tun.materials.get(k).map(|m| m[1]))
                .collect();
            if let Some((i, valid)) = modulus_ratio(&moduli) {
                let k = layers[i];
                return Err(named(StructureError::InvalidParameter {
                    name: format!("{}.e", self.material_names[k]),
                    value: moduli[i],
                    valid,
                }));
            }
        }
        let integrator = IntegratorParams {
            scheme: tun.scheme,
            ..IntegratorParams::default()
        };
        if let (
            &Geometry::Membrane { radius, n },
            Some([mass_per_area, stiffness_per_area, tension]),
        ) = (&self.geometry, tun.membrane)
        {
            MembraneParams {
                radius,
                n,
                mass_per_area,
                stiffness_per_area,
                tension,
                integrator,
            }
            .validate()
            .map_err(named)?;
        }
        integrator.coefficients().map_err(named)?;
        Ok(())
    }

    /// Build the solver with the parameter values `tun` (the one place a model is assembled).
    pub(super) fn build(&self, tun: &Tunables) -> Result<Solver, ModelError> {
        SOLVER_BUILDS.with(|c| c.set(c.get() + 1));
        let integrator = IntegratorParams {
            scheme: tun.scheme,
            ..IntegratorParams::default()
        };
        match &self.geometry {
            &Geometry::Membrane { radius, n } => {
                let [mass_per_area, stiffness_per_area, tension] = tun
                    .membrane
                    .ok_or_else(|| ModelError::new("no membrane data"))?;
                let m = MembraneModel::new(MembraneParams {
                    radius,
                    n,
                    mass_per_area,
                    stiffness_per_area,
                    tension,
                    integrator,
                })
                .map_err(err)?;
                Ok(Solver::Membrane(Box::new(m)))
            }
            g => {
                let mesh = self
                    .mesh
                    .clone()
                    .ok_or_else(|| ModelError::new("no finite-element mesh"))?;
                let (materials, integration) = materials(g, tun, &self.material_names)?;
                let fe_params = FeParams {
                    integration,
                    integrator,
                };
                let m = FeModel::new(mesh, materials, fe_params).map_err(err)?;
                Ok(Solver::Fe(Box::new(m)))
            }
        }
    }

    /// The finite-element mesh of this configuration (`None` for the membrane): the geometry of
    /// the `u_r`, `u_z` and `von_mises` outputs, for writers of the whole body (VTK, the element
    /// stresses). Node and element order are the FMU's.
    pub fn mesh(&self) -> Option<&crate::Mesh> {
        self.mesh.as_ref()
    }

    /// The modelDescription of this configuration.
    pub fn description(&self) -> &ModelDescription {
        &self.description
    }
}

impl<K: StructureKind> Config for StructureConfig<K> {
    type Key = Var;
    fn declared(&self) -> (&Table<Var>, &ModelDescription) {
        (&self.table, &self.description)
    }
}
