//! Physical and structural checks after typed deserialisation. Each message names the key, the value
//! and what would be valid.

use crate::error::num;
use crate::{
    Acceleration, Boundary, Coupling, Ctx, Fe, Gas, Scene, SceneError, Start, StructureModel,
    WallModel,
};

type R = Result<(), SceneError>;

fn positive(ctx: &Ctx<'_>, key: &str, x: f64) -> R {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(ctx.invalid(key, format!("{key} = {}: must be > 0", num(x))))
    }
}

fn non_negative(ctx: &Ctx<'_>, key: &str, x: f64) -> R {
    if x.is_finite() && x >= 0.0 {
        Ok(())
    } else {
        Err(ctx.invalid(key, format!("{key} = {}: must be >= 0", num(x))))
    }
}

fn at_least(ctx: &Ctx<'_>, key: &str, n: u64, min: u64) -> R {
    if n >= min {
        Ok(())
    } else {
        Err(ctx.invalid(key, format!("{key} = {n}: must be >= {min}")))
    }
}

fn within(ctx: &Ctx<'_>, key: &str, x: f64, lo: f64, hi: f64, range: &str) -> R {
    if x >= lo && x <= hi {
        Ok(())
    } else {
        Err(ctx.invalid(key, format!("{key} = {}: must lie in {range}", num(x))))
    }
}

pub(crate) fn validate(s: &Scene, ctx: &Ctx<'_>) -> R {
    if s.case.name.trim().is_empty() {
        return Err(ctx.invalid(
            "case.name",
            "case.name is empty: give the case a name".into(),
        ));
    }
    positive(ctx, "fluid.rho", s.fluid.rho)?;
    positive(ctx, "fluid.p_inf", s.fluid.p_inf)?;
    bubble_and_gas(s, ctx)?;
    if let Some(g) = &s.gravity {
        match (g.enabled, g.froude) {
            (true, None) => return Err(ctx.invalid(
                "gravity.froude",
                "gravity.froude: required when gravity is on (a [gravity] section with enabled = \
                     true, the default); give Fr = p_inf / (rho g r_max) > 0, or enabled = false"
                    .into(),
            )),
            (_, Some(fr)) => positive(ctx, "gravity.froude", fr)?,
            (false, None) => {}
        }
    }
    boundary(s, ctx)?;
    structure(s, ctx)?;
    numerics(s, ctx)?;
    coupling(s, ctx)?;
    output(s, ctx)
}

fn bubble_and_gas(s: &Scene, ctx: &Ctx<'_>) -> R {
    let b = &s.bubble;
    positive(ctx, "bubble.r0", b.r0)?;
    positive(ctx, "bubble.r_max", b.r_max)?;
    if !b.z0.is_finite() {
        return Err(ctx.invalid(
            "bubble.z0",
            format!("bubble.z0 = {}: must be finite", num(b.z0)),
        ));
    }
    if b.r0 > b.r_max {
        return Err(ctx.invalid(
            "bubble.r0",
            format!(
                "bubble.r0 = {}: must not exceed bubble.r_max = {}",
                num(b.r0),
                num(b.r_max)
            ),
        ));
    }
    at_least(ctx, "bubble.panels", b.panels as u64, 4)?;
    let p_inf = s.fluid.p_inf;
    match s.gas {
        Gas::Polytropic { p_g0, gamma } => {
            positive(ctx, "gas.p_g0", p_g0)?;
            positive(ctx, "gas.gamma", gamma)?;
        }
        Gas::Vapour { p_v } => {
            non_negative(ctx, "gas.p_v", p_v)?;
            if p_v >= p_inf {
                return Err(ctx.invalid(
                    "gas.p_v",
                    format!(
                        "gas.p_v = {}: must be < fluid.p_inf = {} (dP = p_inf - p_v drives the collapse)",
                        num(p_v),
                        num(p_inf)
                    ),
                ));
            }
        }
    }
    if b.start == Start::Energy {
        // PHYSICS.md section 5, Eq. 9 with the square root restored: R0dot^2 must be >= 0.
        let a = b.r0 / b.r_max;
        let rho = s.fluid.rho;
        let rdot2 = match s.gas {
            Gas::Polytropic { p_g0, gamma } => {
                let gas = if (gamma - 1.0).abs() < 1e-12 {
                    -3.0 * p_g0 * a.ln()
                } else {
                    p_g0 * (1.0 - a.powf(3.0 * gamma - 3.0)) / (1.0 - gamma)
                };
                2.0 / (3.0 * rho) * (gas - p_inf * (1.0 - a.powi(-3)))
            }
            Gas::Vapour { p_v } => 2.0 / 3.0 * (p_inf - p_v) / rho * (a.powi(-3) - 1.0),
        };
        if rdot2.is_nan() || rdot2 < 0.0 {
            return Err(ctx.invalid(
                "bubble.start",
                format!(
                    "bubble.start = \"energy\": the energy integral gives R0dot^2 = {} < 0 for r0 = {}, \
                     r_max = {} and these gas data (the gas alone would drive the bubble past r_max, \
                     so no initial velocity makes it stop there); use start = \"rest\", a smaller \
                     gas.p_g0 or a larger bubble.r_max",
                    num(rdot2),
                    num(b.r0),
                    num(b.r_max)
                ),
            ));
        }
    }
    Ok(())
}

fn boundary(s: &Scene, ctx: &Ctx<'_>) -> R {
    let b = &s.bubble;
    let gap = b.z0 - b.r0;
    let clear = |what: &str| -> R {
        if gap > 0.0 {
            Ok(())
        } else {
            Err(ctx.invalid(
                "bubble.z0",
                format!(
                    "bubble intersects the {what}: bubble.z0 - bubble.r0 = {} must be > 0",
                    num(gap)
                ),
            ))
        }
    };
    match s.boundary {
        Boundary::FreeField {} => Ok(()),
        Boundary::RigidWall {
            wall_model,
            wall_radius,
            wall_panels,
        } => {
            clear("wall")?;
            positive(ctx, "boundary.wall_radius", wall_radius)?;
            at_least(ctx, "boundary.wall_panels", wall_panels as u64, 1)?;
            if wall_model == WallModel::Panels && wall_radius <= b.r_max {
                return Err(ctx.invalid(
                    "boundary.wall_radius",
                    format!(
                        "boundary.wall_radius = {}: must exceed bubble.r_max = {} (the report uses 100)",
                        num(wall_radius),
                        num(b.r_max)
                    ),
                ));
            }
            Ok(())
        }
        Boundary::RigidSphere {
            sphere_radius,
            sphere_panels,
        }
        | Boundary::CompliantSphere {
            sphere_radius,
            sphere_panels,
        } => {
            positive(ctx, "boundary.sphere_radius", sphere_radius)?;
            at_least(ctx, "boundary.sphere_panels", sphere_panels as u64, 1)?;
            // Sphere centred at z = -R_s: centre distance z0 + R_s must exceed R_s + r0.
            clear("sphere")
        }
        Boundary::CompliantPatch {
            patch_radius,
            patch_panels,
        } => {
            positive(ctx, "boundary.patch_radius", patch_radius)?;
            at_least(ctx, "boundary.patch_panels", patch_panels as u64, 1)?;
            clear("wall")
        }
    }
}

fn structure(s: &Scene, ctx: &Ctx<'_>) -> R {
    let kind = s.boundary.kind();
    let Some(st) = &s.structure else {
        if s.boundary.is_compliant() {
            let models = if kind == "compliant_patch" {
                "model = \"fe\" (mesh = \"layered_wall\") or \"membrane\""
            } else {
                "model = \"fe\" (mesh = \"spherical_shell\")"
            };
            return Err(ctx.invalid(
                "structure",
                format!("structure: missing: boundary.kind = \"{kind}\" needs a [structure] section with {models}"),
            ));
        }
        return Ok(());
    };
    if !s.boundary.is_compliant() {
        return Err(ctx.invalid(
            "structure",
            format!(
                "structure: a [structure] section is given but boundary.kind = \"{kind}\" is rigid; \
                 remove it, or use kind = \"compliant_patch\" or \"compliant_sphere\""
            ),
        ));
    }
    for (name, m) in &st.materials {
        let k = |f: &str| format!("structure.materials.{name}.{f}");
        if let Some(d) = m.density {
            positive(ctx, &k("density"), d)?;
        }
        positive(ctx, &k("youngs_modulus"), m.youngs_modulus)?;
        let key = k("poisson_ratio");
        let nu = m.poisson_ratio;
        if !(nu > -1.0 && nu < 0.5) {
            return Err(ctx.invalid(&key, format!("{key} = {}: must lie in (-1, 0.5)", num(nu))));
        }
    }
    let material = |key: &str, name: &str| -> Result<&crate::Material, SceneError> {
        st.materials.get(name).ok_or_else(|| {
            let defined: Vec<&str> = st.materials.keys().map(String::as_str).collect();
            ctx.invalid(
                key,
                format!(
                    "{key} = \"{name}\": no [structure.materials.{name}]; defined: {}",
                    if defined.is_empty() {
                        "none".to_string()
                    } else {
                        defined.join(", ")
                    }
                ),
            )
        })
    };
    if let Some(fe) = &st.fe {
        match (fe, &s.boundary) {
            (
                Fe::LayeredWall {
                    radial_elements,
                    layers,
                    ..
                },
                Boundary::CompliantPatch { .. },
            ) => {
                at_least(
                    ctx,
                    "structure.fe.radial_elements",
                    *radial_elements as u64,
                    1,
                )?;
                if layers.is_empty() {
                    return Err(ctx.invalid(
                        "structure.fe.layers",
                        "structure.fe.layers: empty: give at least one [[structure.fe.layers]] \
                         (thickness, elements, material)"
                            .into(),
                    ));
                }
                for (i, l) in layers.iter().enumerate() {
                    let k = |f: &str| format!("structure.fe.layers[{i}].{f}");
                    positive(ctx, &k("thickness"), l.thickness)?;
                    at_least(ctx, &k("elements"), l.elements as u64, 1)?;
                    let m = material(&k("material"), &l.material)?;
                    if m.density.is_none() {
                        let key = format!("structure.materials.{}.density", l.material);
                        return Err(ctx.invalid(
                            &key,
                            format!("{key}: required key is missing (layer {i} of the layered wall uses it)"),
                        ));
                    }
                }
            }
            (
                Fe::SphericalShell {
                    thickness,
                    meridional_elements,
                    thickness_elements,
                    material: name,
                    mass_ratio,
                    ..
                },
                Boundary::CompliantSphere { sphere_radius, .. },
            ) => {
                positive(ctx, "structure.fe.thickness", *thickness)?;
                if *thickness >= *sphere_radius {
                    return Err(ctx.invalid(
                        "structure.fe.thickness",
                        format!(
                            "structure.fe.thickness = {}: must be < boundary.sphere_radius = {}",
                            num(*thickness),
                            num(*sphere_radius)
                        ),
                    ));
                }
                at_least(
                    ctx,
                    "structure.fe.meridional_elements",
                    *meridional_elements as u64,
                    1,
                )?;
                at_least(
                    ctx,
                    "structure.fe.thickness_elements",
                    *thickness_elements as u64,
                    1,
                )?;
                let m = material("structure.fe.material", name)?;
                match (m.density, mass_ratio) {
                    (Some(_), Some(_)) => {
                        return Err(ctx.invalid(
                            "structure.fe.mass_ratio",
                            format!(
                                "structure.fe.mass_ratio and structure.materials.{name}.density are both \
                                 given: give exactly one of the two"
                            ),
                        ))
                    }
                    (None, None) => {
                        return Err(ctx.invalid(
                            "structure.fe.mass_ratio",
                            format!(
                                "structure.fe.mass_ratio: missing: the shell needs either it (M*) or \
                                 structure.materials.{name}.density"
                            ),
                        ))
                    }
                    (None, Some(mr)) => positive(ctx, "structure.fe.mass_ratio", *mr)?,
                    (Some(_), None) => {}
                }
            }
            (fe, b) => {
                let (mesh, want) = match fe {
                    Fe::LayeredWall { .. } => ("layered_wall", "spherical_shell"),
                    Fe::SphericalShell { .. } => ("spherical_shell", "layered_wall"),
                };
                return Err(ctx.invalid(
                    "structure.fe.mesh",
                    format!(
                        "structure.fe.mesh = \"{mesh}\": does not fit boundary.kind = \"{}\"; use mesh = \"{want}\"",
                        b.kind()
                    ),
                ));
            }
        }
    }
    if let Some(m) = &st.membrane {
        positive(ctx, "structure.membrane.mass_per_area", m.mass_per_area)?;
        non_negative(
            ctx,
            "structure.membrane.stiffness_per_area",
            m.stiffness_per_area,
        )?;
        non_negative(ctx, "structure.membrane.tension", m.tension)?;
    }
    match st.model {
        StructureModel::Fe if st.fe.is_none() => {
            return Err(ctx.invalid(
                "structure.fe",
                "structure.fe: missing: structure.model = \"fe\" needs a [structure.fe] section".into(),
            ))
        }
        StructureModel::Membrane if !matches!(s.boundary, Boundary::CompliantPatch { .. }) => {
            return Err(ctx.invalid(
                "structure.model",
                format!(
                    "structure.model = \"membrane\": the membrane is a flat patch model; boundary.kind = \
                     \"{kind}\" needs model = \"fe\""
                ),
            ))
        }
        StructureModel::Membrane if st.membrane.is_none() => {
            return Err(ctx.invalid(
                "structure.membrane",
                "structure.membrane: missing: structure.model = \"membrane\" needs a [structure.membrane] \
                 section (mass_per_area, stiffness_per_area, tension)"
                    .into(),
            ))
        }
        _ => {}
    }
    let nm = &st.newmark;
    if let Some(r) = nm.rho_inf {
        within(ctx, "structure.newmark.rho_inf", r, 0.0, 1.0, "[0, 1]")?;
        if nm.beta.is_some() || nm.gamma.is_some() {
            let key = if nm.beta.is_some() {
                "structure.newmark.beta"
            } else {
                "structure.newmark.gamma"
            };
            return Err(ctx.invalid(
                key,
                format!(
                    "{key}: must not be given with structure.newmark.rho_inf (generalised-alpha derives \
                     beta and gamma from rho_inf)"
                ),
            ));
        }
    }
    if let Some(b) = nm.beta {
        if !(b > 0.0 && b <= 0.5) {
            return Err(ctx.invalid(
                "structure.newmark.beta",
                format!("structure.newmark.beta = {}: must lie in (0, 0.5]", num(b)),
            ));
        }
    }
    if let Some(g) = nm.gamma {
        within(ctx, "structure.newmark.gamma", g, 0.5, 1.0, "[0.5, 1]")?;
    }
    Ok(())
}

fn numerics(s: &Scene, ctx: &Ctx<'_>) -> R {
    let n = &s.numerics;
    positive(ctx, "numerics.dphi_max", n.dphi_max)?;
    positive(ctx, "numerics.dt_max", n.dt_max)?;
    if !(n.dt_min_ratio.is_finite() && n.dt_min_ratio >= 1.0) {
        return Err(ctx.invalid(
            "numerics.dt_min_ratio",
            format!(
                "numerics.dt_min_ratio = {}: must be >= 1 (dt_min = dt_max / dt_min_ratio)",
                num(n.dt_min_ratio)
            ),
        ));
    }
    if !(n.quadrature_tol.is_finite() && (1e-10..=1e-4).contains(&n.quadrature_tol)) {
        return Err(ctx.invalid(
            "numerics.quadrature_tol",
            format!(
                "numerics.quadrature_tol = {}: must be within [1e-10, 1e-4] (below 1e-10 the \
                 nearest regular rule cannot deliver it)",
                num(n.quadrature_tol)
            ),
        ));
    }
    positive(ctx, "time.t_end", s.time.t_end)?;
    at_least(ctx, "time.max_steps", s.time.max_steps, 1)
}

fn coupling(s: &Scene, ctx: &Ctx<'_>) -> R {
    match coupling_problem(&s.coupling) {
        Some((key, message)) => Err(ctx.invalid(key, message)),
        None => Ok(()),
    }
}

/// The first invalid value of a `[coupling]` table, as (key path, message), or none. Shared by
/// scenes and by the pair files of `bubble-cosim couple`, which take the same table.
pub fn coupling_problem(c: &Coupling) -> Option<(&'static str, String)> {
    if c.acceleration_in_effect() != Acceleration::None && !c.scheme.is_implicit() {
        return Some((
            "coupling.acceleration",
            format!(
                "coupling.acceleration = \"{}\": needs an implicit scheme (coupling.scheme = \"serial_implicit\" \
                 or \"parallel_implicit\"), or acceleration = \"none\"",
                enum_name(&c.acceleration_in_effect())
            ),
        ));
    }
    if !(c.relaxation > 0.0 && c.relaxation <= 1.0) {
        return Some((
            "coupling.relaxation",
            format!(
                "coupling.relaxation = {}: must lie in (0, 1]",
                num(c.relaxation)
            ),
        ));
    }
    if !(c.tolerance.is_finite() && c.tolerance > 0.0) {
        return Some((
            "coupling.tolerance",
            format!("coupling.tolerance = {}: must be > 0", num(c.tolerance)),
        ));
    }
    if c.min_iterations < 1 {
        return Some((
            "coupling.min_iterations",
            format!(
                "coupling.min_iterations = {}: must be >= 1",
                c.min_iterations
            ),
        ));
    }
    if c.max_iterations < c.min_iterations {
        return Some((
            "coupling.max_iterations",
            format!(
                "coupling.max_iterations = {}: must be >= coupling.min_iterations = {}",
                c.max_iterations, c.min_iterations
            ),
        ));
    }
    if !(c.filter.is_finite() && c.filter >= 0.0) {
        return Some((
            "coupling.filter",
            format!("coupling.filter = {}: must be >= 0", num(c.filter)),
        ));
    }
    if c.extrapolation > 1 {
        return Some((
            "coupling.extrapolation",
            format!(
                "coupling.extrapolation = {}: must be 0 or 1",
                c.extrapolation
            ),
        ));
    }
    if let Some(i) = c.interpolation.filter(|&i| i > 1) {
        return Some((
            "coupling.interpolation",
            format!("coupling.interpolation = {i}: must be 0 or 1"),
        ));
    }
    None
}

fn output(s: &Scene, ctx: &Ctx<'_>) -> R {
    let o = &s.output;
    at_least(ctx, "output.every", o.every.into(), 1)?;
    let mut last = f64::NEG_INFINITY;
    for (i, &t) in o.profile_times.iter().enumerate() {
        let key = format!("output.profile_times[{i}]");
        non_negative(ctx, &key, t)?;
        if t <= last {
            return Err(ctx.invalid(
                &key,
                format!(
                    "{key} = {}: profile times must be ascending (previous {})",
                    num(t),
                    num(last)
                ),
            ));
        }
        last = t;
    }
    Ok(())
}

/// The serde name of a unit enum value.
pub(crate) fn enum_name<T: serde::Serialize>(v: &T) -> String {
    match toml::Value::try_from(v) {
        Ok(toml::Value::String(s)) => s,
        _ => String::new(),
    }
}
