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
    sizes(s, ctx)?;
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
        StructureModel::Membrane if st.preload == crate::Preload::Sudden => {
            return Err(ctx.invalid(
                "structure.preload",
                "structure.preload = \"sudden\": the membrane model is written about its preloaded \
                 state (w = 0 under p_inf), so it starts preloaded; use \"static\" or structure.model = \"fe\""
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
    if let Some(tol) = c.tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
        return Some((
            "coupling.tolerance",
            format!("coupling.tolerance = {}: must be > 0", num(tol)),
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
    if let Some(e) = c.extrapolation.filter(|&e| e > 2) {
        return Some((
            "coupling.extrapolation",
            format!("coupling.extrapolation = {e}: must be 0, 1 or 2"),
        ));
    }
    if c.extrapolation == Some(2) && c.scheme != crate::Scheme::SerialImplicit {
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
    iteration_sizes(c)
}

/// The bounds of the iteration counts and the IQN columns ([`MAX_ITERATIONS`], [`MAX_REUSE`],
/// [`MAX_IQN_COLUMNS`]).
fn iteration_sizes(c: &Coupling) -> Option<(&'static str, String)> {
    if c.max_iterations > MAX_ITERATIONS {
        return Some((
            "coupling.max_iterations",
            format!(
                "coupling.max_iterations = {}: must be <= {MAX_ITERATIONS} (iterations of one \
                 time window; each is a step of both participants)",
                c.max_iterations
            ),
        ));
    }
    if c.reuse > MAX_REUSE {
        return Some((
            "coupling.reuse",
            format!(
                "coupling.reuse = {}: must be <= {MAX_REUSE} (past time windows whose IQN \
                 columns are kept)",
                c.reuse
            ),
        ));
    }
    let reuse = match c.acceleration_in_effect() {
        Acceleration::IqnIls => u64::from(c.reuse),
        Acceleration::IqnJacobian => 0,
        _ => return None,
    };
    let columns = (reuse + 1) * u64::from(c.max_iterations);
    (columns > MAX_IQN_COLUMNS).then(|| {
        (
            "coupling.reuse",
            format!(
                "coupling.reuse = {} with coupling.max_iterations = {}: (reuse + 1) x \
                 max_iterations = {columns} IQN columns, must be <= {MAX_IQN_COLUMNS} (each holds \
                 two vectors of the interface size)",
                c.reuse, c.max_iterations
            ),
        )
    })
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

/// Most elements of a finite-element mesh along its wetted face (`radial_elements`,
/// `meridional_elements`). The wetted nodes are the structure's interface: the fluid sees at
/// most 2000 panels on a surface (`fluid::model::MAX_PANELS`), so 10000 elements give five per
/// panel at the finest fluid mesh; a run with 10000 measured 107 MB peak, one with 100000 failed
/// at 0.9 GB and one with 1000000 allocated 24 GB before it was killed.
pub const MAX_FE_ALONG: usize = 10_000;

/// Most elements of a finite-element mesh through its thickness (the sum of a layered wall's
/// layer `elements`, a shell's `thickness_elements`): the report uses 1 to 12.
pub const MAX_FE_THROUGH: usize = 1_000;

/// Most elements of a finite-element mesh: assembly keeps each element's 64 (row, column) pairs
/// of 16 bytes (1 KiB an element, 100 MiB at this bound) beside the matrices.
pub const MAX_FE_ELEMENTS: usize = 100_000;

/// Most stored entries of one skyline matrix of the finite-element model (2^24 entries of 8 bytes,
/// 128 MiB; the model holds six: stiffness, mass and the factorised effective matrices of up to
/// four step sizes, 768 MiB), estimated by [`fe_profile`].
pub const MAX_FE_PROFILE: u64 = 1 << 24;

/// Most implicit coupling iterations in one time window. A window that has not converged in
/// 1000 fixed-point iterations will not (the shipped studies use at most 200); each iteration is
/// a whole step of both participants, and IQN keeps a column per iteration.
pub const MAX_ITERATIONS: u32 = 1_000;

/// Most past time windows whose IQN columns are reused (`coupling.reuse`; default 8).
pub const MAX_REUSE: u32 = 100;

/// Most IQN columns kept, `(reuse + 1) * max_iterations`: two arrays of 8 bytes per column and
/// interface value (at most 2 x 2001 values, both fields of the parallel scheme on the largest
/// fluid surface), 640 MB at this bound; more columns than interface values are linearly
/// dependent and dropped by the QR filter anyway.
pub const MAX_IQN_COLUMNS: u64 = 10_000;

/// Most profile times (`output.profile_times`): each writes a block of every node of the bubble
/// and the boundary (up to 4002 rows), VTK files and a frame; 1000 blocks are about 400 MB of
/// profiles.csv at the largest meshes.
pub const MAX_PROFILE_TIMES: usize = 1_000;

/// Most steps of a run (`time.max_steps`; default 100000).
pub const MAX_STEPS: u64 = 10_000_000;

/// Largest history a run keeps in memory (for the plots, the summary and interface_loads.csv):
/// `max_steps` rows of about [`ROW_BYTES`] plus 24 bytes per fluid interface node (its pressure,
/// displacement and velocity), at most 2 GiB.
pub const MAX_HISTORY_BYTES: u64 = 2 << 30;

/// Bytes of one history row without its interface fields (the diagnostics of both participants
/// and the coupling, generously).
pub const ROW_BYTES: u64 = 512;

/// The bounds of every size the scene sets, before anything is allocated from it: each message
/// names the key, the value and the bound (the constants above say where each bound comes from).
/// The panel counts are the fluid's (`fluid::model::MAX_PANELS`: a dense system of n panels
/// costs 8 n^2 bytes).
fn sizes(s: &Scene, ctx: &Ctx<'_>) -> R {
    let at_most = |key: &str, n: u64, max: u64, why: &str| -> R {
        if n <= max {
            Ok(())
        } else {
            Err(ctx.invalid(key, format!("{key} = {n}: must be <= {max} ({why})")))
        }
    };
    if let Some(fe) = s.structure.as_ref().and_then(|st| st.fe.as_ref()) {
        let (along_key, along, through_key, through) = match fe {
            Fe::LayeredWall {
                radial_elements,
                layers,
                ..
            } => {
                let mut through = 0u64;
                for (i, l) in layers.iter().enumerate() {
                    let key = format!("structure.fe.layers[{i}].elements");
                    at_most(
                        &key,
                        l.elements as u64,
                        MAX_FE_THROUGH as u64,
                        "elements through the wall",
                    )?;
                    through = through.saturating_add(l.elements as u64);
                }
                (
                    "structure.fe.radial_elements",
                    *radial_elements as u64,
                    "structure.fe.layers",
                    through,
                )
            }
            Fe::SphericalShell {
                meridional_elements,
                thickness_elements,
                ..
            } => (
                "structure.fe.meridional_elements",
                *meridional_elements as u64,
                "structure.fe.thickness_elements",
                *thickness_elements as u64,
            ),
        };
        at_most(
            along_key,
            along,
            MAX_FE_ALONG as u64,
            "elements along the wetted face: five per fluid panel at the finest fluid mesh",
        )?;
        if through > MAX_FE_THROUGH as u64 {
            return Err(ctx.invalid(
                through_key,
                format!(
                    "{through_key}: {through} elements through the thickness: must be <= {MAX_FE_THROUGH}"
                ),
            ));
        }
        let elements = along * through;
        if elements > MAX_FE_ELEMENTS as u64 {
            return Err(ctx.invalid(
                along_key,
                format!(
                    "{along_key} = {along} with {through} elements through the thickness: {elements} \
                     elements, must be <= {MAX_FE_ELEMENTS} (assembly keeps 1 KiB per element)"
                ),
            ));
        }
        let profile = fe_profile(along, through);
        if profile > MAX_FE_PROFILE {
            return Err(ctx.invalid(
                along_key,
                format!(
                    "{along_key} = {along} with {through} elements through the thickness: the \
                     stiffness matrix would hold about {profile} entries ({} MiB), must be <= \
                     {MAX_FE_PROFILE} ({} MiB); use fewer elements through the thickness",
                    (profile * 8) >> 20,
                    (MAX_FE_PROFILE * 8) >> 20
                ),
            ));
        }
    }
    let times = s.output.profile_times.len();
    if times > MAX_PROFILE_TIMES {
        return Err(ctx.invalid(
            "output.profile_times",
            format!(
                "output.profile_times: {times} times, must be at most {MAX_PROFILE_TIMES} (each \
                 writes a block of every node of the bubble and the boundary)"
            ),
        ));
    }
    at_most(
        "time.max_steps",
        s.time.max_steps,
        MAX_STEPS,
        "the run keeps a history row per step in memory",
    )?;
    // a boundary past the fluid's panel bound (`fluid::model::MAX_PANELS`, 2000) is refused
    // by the fluid's rule, at its key
    if s.boundary.panels() > 2000 {
        return Ok(());
    }
    let interface = if s.boundary.is_compliant() {
        s.boundary.panels() as u64 + 1
    } else {
        0
    };
    let per_step = ROW_BYTES + 24 * interface;
    let history = s.time.max_steps.saturating_mul(per_step);
    if history > MAX_HISTORY_BYTES {
        return Err(ctx.invalid(
            "time.max_steps",
            format!(
                "time.max_steps = {}: the history kept in memory could reach {} MiB ({ROW_BYTES} \
                 bytes a step plus 24 per interface node, {interface} nodes), must be <= {} MiB; \
                 give time.max_steps <= {} or fewer boundary panels",
                s.time.max_steps,
                history >> 20,
                MAX_HISTORY_BYTES >> 20,
                MAX_HISTORY_BYTES / per_step
            ),
        ));
    }
    Ok(())
}

/// Stored entries of one skyline matrix of a structured mesh of `along` x `through` quadrilaterals
/// (an upper estimate, checked against the assembled matrices by the structure's tests):
/// 2 (along + 1)(through + 1) degrees of freedom, each column reaching back at most two level
/// sets of the reverse Cuthill-McKee order (whose level sets run across the short side: at most
/// min + 2 nodes of two degrees of freedom each).
pub fn fe_profile(along: u64, through: u64) -> u64 {
    let dofs = 2 * (along + 1) * (through + 1);
    let band = 4 * (along.min(through) + 2) + 2;
    dofs.saturating_mul(band)
}

/// The serde name of a unit enum value.
pub(crate) fn enum_name<T: serde::Serialize>(v: &T) -> String {
    match toml::Value::try_from(v) {
        Ok(toml::Value::String(s)) => s,
        _ => String::new(),
    }
}
