//! The validated configuration of one fluid FMU: the variable table ([`Var`]), the interface
//! geometry and the modelDescription.

use super::*;

/// Keys of the fluid's variable table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Var {
    /// A scalar parameter.
    Param(Param),
    /// Parameters `m_if[i]`.
    MIf,
    /// Inputs `vn[i]`.
    Vn,
    /// Outputs `p[i]`.
    P,
    /// A scalar Real output.
    Out(FluidOutput),
    /// The Boolean output `collapsed`.
    Collapsed,
    /// Outputs `r_b[j]`.
    Rb,
    /// Outputs `z_b[j]`.
    Zb,
    /// Calculated parameters `r_if[i]`.
    RIf,
    /// Calculated parameters `z_if[i]`.
    Zif,
    /// Outputs `phi_b[j]`: the potential at the bubble nodes.
    PhiB,
    /// Outputs `vn_b[j]`: the bubble surface's normal velocity, positive out of the bubble.
    VnB,
    /// Outputs `speed_b[j]`: the fluid speed at the bubble nodes.
    SpeedB,
    /// Outputs `phi_if[i]`: the potential at the interface nodes.
    PhiIf,
    /// Outputs `speed_if[i]`: the fluid speed at the interface nodes.
    SpeedIf,
}

/// The validated configuration of one fluid FMU: start values, node counts, interface geometry
/// and the variable table. Read once from the scene; instances share it.
#[derive(Debug)]
pub struct FluidConfig {
    pub(super) start: Tunables,
    pub(super) n_if: usize,
    pub(super) n_b: usize,
    pub(super) r_if: Vec<f64>,
    pub(super) z_if: Vec<f64>,
    pub(super) table: Table<Var>,
    pub(super) description: ModelDescription,
}

impl FluidConfig {
    /// The one conversion and validation of a scene for the fluid: its start values through the
    /// adapter's parameter check (`rules::check`: the Froude number, then
    /// [`FluidParams::validate`]), the interface geometry and the variable table. A broken rule
    /// is a violation at its scene key path.
    pub fn new(sc: &scene::Scene) -> Result<Self, scene::Violation> {
        CONFIG_BUILDS.with(|c| c.set(c.get() + 1));
        let start = start_values(sc);
        rules::check(&start, sc)?;
        let internal = |e: ModelError| scene::Violation {
            key: "fluid".into(),
            valid: e.message,
        };
        let (r_if, z_if) = interface_nodes(&start.params.boundary, start.params.r_max);
        let (n_if, n_b) = (r_if.len(), sc.bubble.panels + 1);
        let mut t = Table::new(Some("1"));
        Param::declare(&mut t, &start, Var::Param);
        t.parameter_array(Var::MIf, "m_if", 700_000, n_if, RIGID_MASS,
            "structure mass per area behind the interface node (locally reacting start); 1e300 = rigid");
        t.input_array(
            Var::Vn,
            "vn",
            100_000,
            n_if,
            0.0,
            "structure normal velocity, positive into the fluid (dphi/dn = -vn)",
        );
        t.output_array(
            Var::P,
            "p",
            200_000,
            n_if,
            "absolute pressure on the interface node",
        );
        FluidOutput::declare(&mut t, 1000, Var::Out);
        t.output(
            Var::Collapsed,
            "collapsed",
            2000,
            VarType::Boolean,
            "the poles have met",
        );
        t.output_array(
            Var::Rb,
            "r_b",
            300_000,
            n_b,
            "radial coordinate of bubble node (north to south)",
        );
        t.output_array(
            Var::Zb,
            "z_b",
            400_000,
            n_b,
            "axial coordinate of bubble node",
        );
        t.calculated_array(
            Var::RIf,
            "r_if",
            500_000,
            n_if,
            "radial coordinate of the interface node",
        );
        t.calculated_array(
            Var::Zif,
            "z_if",
            600_000,
            n_if,
            "axial coordinate of the interface node",
        );
        t.output_array(
            Var::PhiB,
            "phi_b",
            800_000,
            n_b,
            "velocity potential at the bubble node",
        );
        t.output_array(
            Var::VnB,
            "vn_b",
            900_000,
            n_b,
            "normal velocity of the bubble surface at the node, positive out of the bubble",
        );
        t.output_array(
            Var::SpeedB,
            "speed_b",
            1_000_000,
            n_b,
            "fluid speed |grad phi| at the bubble node",
        );
        t.output_array(
            Var::PhiIf,
            "phi_if",
            1_100_000,
            n_if,
            "velocity potential at the interface node",
        );
        t.output_array(
            Var::SpeedIf,
            "speed_if",
            1_200_000,
            n_if,
            "fluid speed |grad phi| at the interface node",
        );
        let mut description = ModelDescription {
            model_name: format!("{MODEL_IDENTIFIER} ({})", sc.case.name),
            model_identifier: MODEL_IDENTIFIER.into(),
            description: match start.params.model {
                BubbleModel::BoundaryElement => format!(
                    "Axisymmetric boundary-element bubble model; scene {}",
                    sc.case.name
                ),
                BubbleModel::Spherical => format!(
                    "Spherical bubble model with translation (docs/SPHERICAL.md); scene {}",
                    sc.case.name
                ),
            },
            generation_tool: format!("bubble-cosim {}", env!("CARGO_PKG_VERSION")),
            version: env!("CARGO_PKG_VERSION").into(),
            can_interpolate_inputs: true,
            provides_directional_derivative: false,
            log_categories: vec![(
                "logFluid".into(),
                "Bubble model messages (sub-steps, collapse)".into(),
            )],
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: sc.time.t_end,
                step_size: sc.numerics.dt_max,
                tolerance: None,
            },
            variables: t.variables(),
            resources_identity: sc.to_toml_string(),
            sizes: Vec::new(),
        };
        if n_if > 0 {
            // The linearised step (fluid::model::linearise or fluid::spherical::jacobian,
            // adapter.rs): d p / d vn.
            description.provide_derivatives("p", "vn");
        }
        // FMI 3.0 array variables (fmi2_slave::fmi3): the interface and the bubble surface
        description.declare_size(
            "n_interface",
            "number of interface nodes (fixed by the embedded scene)",
            n_if,
            &["m_if", "vn", "p", "r_if", "z_if", "phi_if", "speed_if"],
        );
        description.declare_size(
            "n_bubble",
            "number of bubble surface nodes (fixed by the embedded scene)",
            n_b,
            &["r_b", "z_b", "phi_b", "vn_b", "speed_b"],
        );
        description.check().map_err(internal)?;
        Ok(FluidConfig {
            start,
            n_if,
            n_b,
            r_if,
            z_if,
            table: t,
            description,
        })
    }

    /// The modelDescription of this configuration.
    pub fn description(&self) -> &ModelDescription {
        &self.description
    }
}

impl Config for FluidConfig {
    type Key = Var;
    fn declared(&self) -> (&Table<Var>, &ModelDescription) {
        (&self.table, &self.description)
    }
}
