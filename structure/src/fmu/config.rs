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

/// The body geometry and discretisation, validated against the scene's boundary.
#[derive(Debug, Clone)]
pub(super) enum Geometry {
    Membrane {
        radius: f64,
        n: usize,
    },
    LayeredWall {
        radius: f64,
        radial_elements: usize,
        edge: EdgeCondition,
        /// (thickness, elements, material index)
        layers: Vec<(f64, usize, usize)>,
        integration: crate::Integration,
    },
    SphericalShell {
        radius: f64,
        thickness: f64,
        meridional_elements: usize,
        thickness_elements: usize,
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
    pub(super) start: Tunables,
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
    /// Validate the scene's structure data for the kind `K` and declare the variables.
    pub fn new(sc: &scene::Scene) -> Result<Self, ModelError> {
        let kind = K::KIND;
        let st = sc
            .structure
            .as_ref()
            .ok_or_else(|| ModelError::new("the scene has no [structure] section"))?;
        let material_names: Vec<String> = st.materials.keys().cloned().collect();
        let mut materials = Vec::new();
        for (name, m) in st.materials.iter().filter(|_| kind == Kind::Fe) {
            let rho = density(sc, name)
                .map_err(err)?
                .ok_or_else(|| ModelError::new(format!("material {name} has no density")))?;
            materials.push([rho, m.youngs_modulus, m.poisson_ratio]);
        }
        let index = |name: &str| {
            material_names
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| ModelError::new(format!("material {name}: not defined")))
        };
        let (membrane, geometry) = match kind {
            Kind::Membrane => {
                let m = st.membrane.as_ref().ok_or_else(|| {
                    ModelError::new(
                        "structure.model = membrane needs a [structure.membrane] section",
                    )
                })?;
                let radius = match sc.boundary {
                    scene::Boundary::CompliantPatch { patch_radius, .. } => patch_radius,
                    _ => {
                        return Err(ModelError::new(
                            "the membrane model needs boundary.kind = compliant_patch",
                        ))
                    }
                };
                let g = Geometry::Membrane {
                    radius,
                    n: sc.boundary.panels(),
                };
                (Some([m.mass_per_area, m.stiffness_per_area, m.tension]), g)
            }
            Kind::Fe => {
                let fe = st.fe.as_ref().ok_or_else(|| {
                    ModelError::new("structure.model = fe needs a [structure.fe] section")
                })?;
                let integration = match fe.integration() {
                    scene::Integration::Full => crate::Integration::Full,
                    scene::Integration::Selective => crate::Integration::SelectiveReduced,
                    scene::Integration::Bbar => crate::Integration::BBar,
                };
                let g = match (fe, &sc.boundary) {
                    (
                        scene::Fe::LayeredWall {
                            radial_elements,
                            edge,
                            layers,
                            ..
                        },
                        scene::Boundary::CompliantPatch { patch_radius, .. },
                    ) => Geometry::LayeredWall {
                        radius: *patch_radius,
                        radial_elements: *radial_elements,
                        edge: edge_of(*edge),
                        layers: layers
                            .iter()
                            .map(|l| Ok((l.thickness, l.elements, index(&l.material)?)))
                            .collect::<Result<_, ModelError>>()?,
                        integration,
                    },
                    (scene::Fe::LayeredWall { .. }, _) => {
                        return Err(ModelError::new(
                            "a layered wall needs boundary.kind = compliant_patch",
                        ))
                    }
                    (
                        scene::Fe::SphericalShell {
                            thickness,
                            meridional_elements,
                            thickness_elements,
                            material,
                            ..
                        },
                        scene::Boundary::CompliantSphere { sphere_radius, .. },
                    ) => Geometry::SphericalShell {
                        radius: *sphere_radius,
                        thickness: *thickness,
                        meridional_elements: *meridional_elements,
                        thickness_elements: *thickness_elements,
                        material: index(material)?,
                        integration,
                    },
                    (scene::Fe::SphericalShell { .. }, _) => {
                        return Err(ModelError::new(
                            "a spherical shell needs boundary.kind = compliant_sphere",
                        ))
                    }
                };
                (None, g)
            }
        };
        let scheme = scheme_of(&st.newmark);
        let start = Tunables {
            p_inf: sc.fluid.p_inf,
            materials,
            membrane,
            scheme,
        };
        let (n_if, n_nodes, n_elem) = match &geometry {
            Geometry::Membrane { n, .. } => (n + 1, 0, 0),
            // The mesh generators are cheap (no assembly): the node counts without a model.
            g => {
                let m = mesh(g, &start, &material_names)?.0;
                (m.wetted.len(), m.n_nodes(), m.elements.len())
            }
        };
        let mut cfg = StructureConfig {
            kind,
            marker: PhantomData,
            material_names,
            geometry,
            start,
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
    }

    /// The scene's rules ([`check_scene`]: the numerics' validate functions and the ranges of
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
                .filter_map(|&(_, _, k)| tun.materials.get(k).map(|m| m[1]))
                .collect();
            if let Some((i, valid)) = modulus_ratio(&moduli) {
                let k = layers[i].2;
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
                let (mesh, materials, integration) = mesh(g, tun, &self.material_names)?;
                let fe_params = FeParams {
                    integration,
                    integrator,
                };
                let m = FeModel::new(mesh, materials, fe_params).map_err(err)?;
                Ok(Solver::Fe(Box::new(m)))
            }
        }
    }
}

/// The finite-element mesh a scene's structure FMU builds (`None` for the membrane or a scene
/// without a structure): the geometry of the `u_r`, `u_z` and `von_mises` outputs, for writers
/// of the whole body (VTK). Node and element order are the FMU's.
pub fn fe_mesh(sc: &scene::Scene) -> Result<Option<crate::Mesh>, ModelError> {
    match sc.structure.as_ref().map(|s| s.model) {
        Some(scene::StructureModel::Fe) => {
            let cfg = StructureConfig::<FeKind>::new(sc)?;
            Ok(Some(
                mesh(&cfg.geometry, &cfg.start, &cfg.material_names)?.0,
            ))
        }
        _ => Ok(None),
    }
}

impl<K: StructureKind> Config for StructureConfig<K> {
    type Key = Var;
    fn declared(&self) -> (&Table<Var>, &ModelDescription) {
        (&self.table, &self.description)
    }
}
