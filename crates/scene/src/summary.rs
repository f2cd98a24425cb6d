//! `Scene::summary`: what a run would instantiate (printed by `bubble-cosim check`).

use std::fmt::Write;

use crate::error::short as num;
use crate::validate::enum_name;
use crate::{Boundary, Fe, Gas, Integrator, Scene, StructureModel, WallModel};

pub(crate) fn summary(s: &Scene) -> String {
    let mut o = String::new();
    let w = &mut o;
    let _ = writeln!(w, "case {}", s.case.name);
    if !s.case.description.is_empty() {
        let _ = writeln!(w, "  {}", s.case.description.trim());
    }
    let names: Vec<&str> = s.participants().iter().map(|p| p.name()).collect();
    let _ = writeln!(w, "participants: {}", names.join(" + "));
    let b = &s.bubble;
    let gas = match s.gas {
        Gas::Polytropic { p_g0, gamma } => {
            format!(
                "polytropic gas p_g0 = {}, gamma = {}",
                num(p_g0),
                num(gamma)
            )
        }
        Gas::Vapour { p_v } => format!("vapour p_v = {}", num(p_v)),
    };
    let _ = writeln!(
        w,
        "fluid (boundary elements): rho = {}, p_inf = {}, gravity {}",
        num(s.fluid.rho),
        num(s.fluid.p_inf),
        match s.froude() {
            Some(fr) => format!("on (Fr = {}, g = {})", num(fr), num(s.g())),
            None => "off".into(),
        }
    );
    let _ = writeln!(
        w,
        "  bubble: {} panels ({} nodes), r0 = {}, z0 = {}, r_max = {}, start {}, {gas}",
        b.panels,
        b.panels + 1,
        num(b.r0),
        num(b.z0),
        num(b.r_max),
        enum_name(&b.start)
    );
    let boundary = match &s.boundary {
        Boundary::FreeField {} => "free field (bubble panels only)".to_string(),
        Boundary::RigidWall {
            wall_model: WallModel::Image,
            ..
        } => "rigid wall z = 0 by image source (no wall panels)".to_string(),
        Boundary::RigidWall {
            wall_model: WallModel::Panels,
            wall_radius,
            wall_panels,
        } => format!(
            "rigid wall z = 0: {wall_panels} panels out to r = {}",
            num(*wall_radius)
        ),
        Boundary::RigidSphere {
            sphere_radius,
            sphere_panels,
        } => format!(
            "rigid sphere R_s = {} centred at z = -{0}: {sphere_panels} panels",
            num(*sphere_radius)
        ),
        Boundary::CompliantPatch {
            patch_radius,
            patch_panels,
        } => format!(
            "compliant patch r < {} in a rigid wall z = 0 (image source): {patch_panels} panels, {} interface nodes",
            num(*patch_radius),
            patch_panels + 1
        ),
        Boundary::CompliantSphere {
            sphere_radius,
            sphere_panels,
        } => format!(
            "compliant sphere R_s = {} centred at z = -{0}: {sphere_panels} panels, {} interface nodes",
            num(*sphere_radius),
            sphere_panels + 1
        ),
    };
    let _ = writeln!(w, "  boundary: {boundary}");
    let _ = writeln!(
        w,
        "  total fluid panels {}; surface {}, tangential {}, pressure {}, smoothing {}, remesh {}",
        b.panels + s.boundary.panels(),
        enum_name(&s.numerics.surface),
        enum_name(&s.numerics.tangential()),
        enum_name(&s.numerics.pressure),
        match s.numerics.smoothing_interval {
            0 => "off".to_string(),
            n => format!("every {n} steps"),
        },
        s.numerics.remesh
    );
    match &s.structure {
        None => {
            let _ = writeln!(w, "structure: none (rigid or no boundary); no coupling");
        }
        Some(st) => {
            let fluid_nodes = s.boundary.panels() + 1;
            match st.model {
                StructureModel::Membrane => {
                    let m = st.membrane.as_ref().expect("validated");
                    let _ = writeln!(
                        w,
                        "structure (spring-backed membrane): m = {}, K = {}, T = {}, {fluid_nodes} nodes",
                        num(m.mass_per_area),
                        num(m.stiffness_per_area),
                        num(m.tension)
                    );
                }
                StructureModel::Fe => {
                    let fe = st.fe.as_ref().expect("validated");
                    let (elements, nodes) = fe.size();
                    let (mesh, interface) = match fe {
                        Fe::LayeredWall {
                            radial_elements,
                            edge,
                            layers,
                            ..
                        } => {
                            let ls: Vec<String> = layers
                                .iter()
                                .map(|l| {
                                    format!(
                                        "{} x {} elements of {}",
                                        num(l.thickness),
                                        l.elements,
                                        l.material
                                    )
                                })
                                .collect();
                            (
                                format!(
                                    "layered wall, {radial_elements} radial elements, layers [{}], edge {}, base fixed",
                                    ls.join("; "),
                                    enum_name(edge)
                                ),
                                radial_elements + 1,
                            )
                        }
                        Fe::SphericalShell {
                            thickness,
                            meridional_elements,
                            thickness_elements,
                            material,
                            ..
                        } => (
                            format!(
                                "spherical shell t = {}, {meridional_elements} x {thickness_elements} elements of {material} (density {})",
                                num(*thickness),
                                s.material_density(material).map(num).unwrap_or_default()
                            ),
                            meridional_elements + 1,
                        ),
                    };
                    let _ = writeln!(
                        w,
                        "structure (finite elements): {mesh}; {elements} elements, {nodes} nodes, {} dofs, integration {}",
                        2 * nodes,
                        enum_name(&fe.integration())
                    );
                    let nm = &st.newmark;
                    let _ = writeln!(
                        w,
                        "  time integration: {}",
                        match nm.rho_inf {
                            Some(r) => format!(
                                "generalised-alpha rho_inf = {} (beta and gamma from rho_inf)",
                                num(r)
                            ),
                            None => format!(
                                "Newmark beta = {}, gamma = {}",
                                num(nm.beta()),
                                num(nm.gamma())
                            ),
                        }
                    );
                    let _ = writeln!(
                        w,
                        "  interface: {fluid_nodes} fluid nodes, {interface} structure nodes{}",
                        if fluid_nodes == interface {
                            " (matching)"
                        } else {
                            " (mapped by arc length)"
                        }
                    );
                }
            }
            let c = &s.coupling;
            let implicit = if c.scheme.is_implicit() {
                format!(
                    ", acceleration {}, relaxation {}, tolerance {} ({} on {}), iterations {}..{}",
                    enum_name(&c.acceleration_in_effect()),
                    num(c.relaxation),
                    num(c.tolerance_in_effect()),
                    enum_name(&c.measure),
                    enum_name(&c.convergence_field()),
                    c.min_iterations,
                    c.max_iterations
                )
            } else {
                String::new()
            };
            let _ = writeln!(
                w,
                "coupling: {}{implicit}, extrapolation order {}, interpolation order {}",
                enum_name(&c.scheme),
                c.extrapolation_order(),
                c.interpolation_order()
            );
        }
    }
    let n = &s.numerics;
    let control = match n.integrator {
        Integrator::Heun => format!("dphi_max = {}", num(n.dphi_max)),
        Integrator::BogackiShampine => {
            format!("bogacki_shampine, tolerance = {}", num(n.tolerance))
        }
        Integrator::DormandPrince => {
            format!("dormand_prince, tolerance = {}", num(n.tolerance))
        }
    };
    let _ = writeln!(
        w,
        "time: t_end = {}, max_steps = {}, dt in [{}, {}], {control}",
        num(s.time.t_end),
        s.time.max_steps,
        num(n.dt_min()),
        num(n.dt_max),
    );
    let _ = writeln!(
        w,
        "output: every {} steps, {} profile times, plots {}",
        s.output.every,
        s.output.profile_times.len(),
        s.output.plots
    );
    o
}
