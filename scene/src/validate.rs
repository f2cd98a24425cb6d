//! The scene's own checks after typed deserialisation: what is about the file itself (a name, the
//! sections a boundary or structure model needs, names that refer to defined materials, keys that
//! exclude each other, the master's run length, coupling and output settings). Each message names the
//! key, the value and what would be valid.
//!
//! The physical and numerical ranges (densities, radii, panel counts, the energy-integral start,
//! materials, Newmark coefficients ...) are not here: they live once, in the numerics' parameter
//! types, and reach a scene through a [`Check`](crate::Check) (see `rules.rs`).

use crate::error::num;
use crate::{Acceleration, Boundary, Coupling, Ctx, Fe, Scene, SceneError, StructureModel};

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

pub(crate) fn validate(s: &Scene, ctx: &Ctx<'_>) -> R {
    if let Some(why) = case_name_problem(&s.case.name) {
        return Err(ctx.invalid(
            "case.name",
            format!(
                "case.name = {:?}: {why}; a case name is 1 to {MAX_NAME} characters of \
                 A-Z a-z 0-9 _ . - not starting with '.' (it names the output folder and the \
                 SSP file)",
                s.case.name
            ),
        ));
    }
    if let Some(g) = &s.gravity {
        if g.enabled && g.froude.is_none() {
            return Err(ctx.invalid(
                "gravity.froude",
                "gravity.froude: required when gravity is on (a [gravity] section with enabled = \
                     true, the default); give Fr = p_inf / (rho g r_max) > 0, or enabled = false"
                    .into(),
            ));
        }
    }
    structure(s, ctx)?;
    numerics(s, ctx)?;
    coupling(s, ctx)?;
    output(s, ctx)
}

/// Longest case name.
pub const MAX_NAME: usize = 64;

/// Why `name` is not a case name, or `None`: a case name becomes a file name (`out/<name>`,
/// `<pack dir>/<name>.ssp`), so it is 1 to [`MAX_NAME`] characters of `[A-Za-z0-9_.-]` and
/// does not start with `.` (no `..`, no hidden file, no separator, no absolute path).
pub fn case_name_problem(name: &str) -> Option<String> {
    if name.is_empty() {
        return Some("is empty".into());
    }
    if name.chars().count() > MAX_NAME {
        return Some(format!("is {} characters long", name.chars().count()));
    }
    if name.starts_with('.') {
        return Some("starts with '.'".into());
    }
    name.chars()
        .find(|c| !(c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '-')))
        .map(|c| format!("contains {c:?}"))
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
            (Fe::LayeredWall { layers, .. }, Boundary::CompliantPatch { .. }) => {
                for (i, l) in layers.iter().enumerate() {
                    let k = |f: &str| format!("structure.fe.layers[{i}].{f}");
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
                    material: name,
                    mass_ratio,
                    ..
                },
                Boundary::CompliantSphere { .. },
            ) => {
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
                    (None, Some(_)) | (Some(_), None) => {}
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
    if nm.rho_inf.is_some() && (nm.beta.is_some() || nm.gamma.is_some()) {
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
    Ok(())
}

/// The master's run length (the step limits are the fluid's, in its parameters).
fn numerics(s: &Scene, ctx: &Ctx<'_>) -> R {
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
    if c.acceleration_in_effect() == Acceleration::IqnJacobian
        && c.scheme != crate::Scheme::SerialImplicit
    {
        return Some((
            "coupling.acceleration",
            "coupling.acceleration = \"iqn_jacobian\": needs coupling.scheme = \"serial_implicit\" \
             (the Jacobian of the serial iteration x = B(A(x)) is the product of the participants')"
                .to_owned(),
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
    if c.extrapolation > 2 {
        return Some((
            "coupling.extrapolation",
            format!(
                "coupling.extrapolation = {}: must be 0, 1 or 2",
                c.extrapolation
            ),
        ));
    }
    if c.extrapolation == 2 && c.scheme != crate::Scheme::SerialImplicit {
        return Some((
            "coupling.extrapolation",
            "coupling.extrapolation = 2 (the quadratic first guess) is for serial_implicit only: the explicit schemes' lagged inputs are at most linear, and the parallel scheme's pressure history keeps two values".to_string(),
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
    at_least(ctx, "output.vtk_segments", o.vtk_segments.into(), 3)?;
    if o.vtk_segments > 720 {
        return Err(ctx.invalid(
            "output.vtk_segments",
            format!(
                "output.vtk_segments = {}: must be <= 720 (segments of a surface of revolution)",
                o.vtk_segments
            ),
        ));
    }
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
