//! `bubble-cosim crosscheck-layout OUTDIR`: the FMI Cross-Check repository layout of our FMUs,
//! `OUTDIR/fmus/2.0/cs/linux64/bubble-cosim/<version>/<Model>/` (and the FMI 3.0 FMUs under
//! `fmus/3.0/`, array variables in one CSV column each) with `<Model>.fmu`,
//! `<Model>_ref.csv`, `<Model>_ref.opt`, `<Model>_in.csv` (models with inputs) and `ReadMe.md`
//! (rules: modelica/fmi-cross-check, FMI-CROSS-CHECK-RULES.md 9.1.4-9.1.5; checked by
//! `python -m fmpy.cross_check.validate_vendor_repo OUTDIR`).
//!
//! One model per modelIdentifier, so that `<Model>` is at once the folder, the FMU's file name and
//! its modelIdentifier: `bubble_fluid` (rigid_wall, no inputs), `bubble_membrane` (membrane_dz with
//! the spring-backed membrane, pressure input) and `bubble_structure` (the finite-element shell of
//! compliant_sphere, pressure input).
//!
//! The reference is computed by the exporting tool itself: the same [`fmi2_slave::Model`]
//! implementations the FMUs export, driven in-process through [`Local`] (the master's in-process
//! participant), with the call sequence of a fixed-step FMI 2.0 CS host as fmpy's `simulate_fmu`
//! runs it: setup experiment (no tolerance, stop time set), enter Initialization Mode, inputs at
//! the start time, exit; sample; then per step: inputs at the step's start `t` (linear
//! interpolation in `_in.csv`, first and last values held outside it), `fmi2DoStep(t, t_next - t)`
//! with `t_next = (n + 1) * StepSize`, sample at `t_next`. The FMUs' DefaultExperiment equals the
//! `_ref.opt` (StopTime, StepSize), so a host that takes its communication step from the
//! modelDescription (fmpy's cross-check runner does) takes the same steps.

use crate::participant::{Local, Participant, ParticipantError, StepOutcome};
use crate::system::count_indexed;
use anyhow::{bail, Context};
use fmi2_slave::description::FmiVersion;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The tool folder name of the layout.
pub const TOOL: &str = "bubble-cosim";
/// The tool version folder: the workspace version.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
/// `RelTol` of the `_ref.opt` files: the cross-check rules' example value. None of our FMUs uses a
/// tolerance (the fluid's step control is dphi_max / dt_max, the structures are fixed-step
/// implicit); hosts pass it to fmi2SetupExperiment, where it is ignored.
pub const REL_TOL: f64 = 1e-4;

/// Which model an entry exports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Fluid,
    Fe,
    Membrane,
}

impl Kind {
    /// modelIdentifier = folder = FMU file name.
    pub fn model_identifier(self) -> &'static str {
        match self {
            Kind::Fluid => "bubble_fluid",
            Kind::Fe => structure::fmu::Kind::Fe.model_identifier(),
            Kind::Membrane => structure::fmu::Kind::Membrane.model_identifier(),
        }
    }
}

/// A pressure input: `p[i](t) = p_inf + dp * shape(i) * a(t)`, with `a` piecewise linear through
/// `(times[k], amps[k])` (strictly increasing times: no input events).
#[derive(Debug, Clone)]
pub struct PressurePulse {
    pub dp: f64,
    pub times: Vec<f64>,
    pub amps: Vec<f64>,
    /// Spatial shape over the interface nodes, `k = 0..n` (node 1 on the axis / north pole).
    pub shape: fn(k: usize, n: usize) -> f64,
    pub shape_text: &'static str,
}

/// One model of the layout.
#[derive(Debug, Clone)]
pub struct Entry {
    pub kind: Kind,
    pub scene_file: &'static str,
    pub scene_text: &'static str,
    /// `--set` overrides applied to the scene (the effective scene is in the FMU's resources).
    pub overrides: Vec<String>,
    pub stop_time: f64,
    pub step_size: f64,
    /// Variables of `_ref.csv` (outputs; the rules recommend at most 10).
    pub outputs: Vec<&'static str>,
    pub input: Option<PressurePulse>,
    pub about: &'static str,
}

impl Entry {
    pub fn model(&self) -> &'static str {
        self.kind.model_identifier()
    }
    pub fn scene(&self) -> anyhow::Result<scene::Scene> {
        scene::from_str_with_overrides(self.scene_text, self.scene_file, &self.overrides)
            .map_err(|e| anyhow::anyhow!("{e}"))
    }
}

fn uniform_with_p2(k: usize, n: usize) -> f64 {
    // 1 + 0.5 cos(2 theta) with theta from the north (k = 0) to the south pole: no net vertical
    // force on the sphere (no rigid-body heave), a breathing plus a P2 load.
    let theta = std::f64::consts::PI * k as f64 / (n - 1).max(1) as f64;
    1.0 + 0.5 * (2.0 * theta).cos()
}

fn falling_to_the_edge(k: usize, n: usize) -> f64 {
    1.0 - 0.5 * k as f64 / (n - 1).max(1) as f64
}

/// The models of the layout, short runs (at most a few hundred rows).
pub fn entries() -> Vec<Entry> {
    let set = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    vec![
        Entry {
            kind: Kind::Fluid,
            scene_file: "scenes/rigid_wall.toml",
            scene_text: include_str!("../../../scenes/rigid_wall.toml"),
            overrides: set(&["time.t_end=1.0", "output.profile_times=[0.5, 1.0]"]),
            stop_time: 1.0,
            step_size: 0.01,
            outputs: vec![
                "z_north",
                "z_south",
                "volume",
                "p_gas",
                "speed_max",
                "r_eq",
                "z_centroid",
            ],
            input: None,
            about: "The boundary-element bubble alone over a flat rigid wall (image source): \
                    growth of an explosion bubble from R0 = 0.4 at Z0 = 1.5 to its maximum and \
                    the start of the collapse. A rigid scene has no interface, so the FMU has \
                    no inputs. The FMU sub-steps internally by its own step rule (dt_next) \
                    within each communication step.",
        },
        Entry {
            kind: Kind::Membrane,
            scene_file: "scenes/membrane_dz.toml",
            scene_text: include_str!("../../../scenes/membrane_dz.toml"),
            overrides: set(&[
                "structure.model=membrane",
                "time.t_end=2.0",
                "output.profile_times=[1.0]",
            ]),
            stop_time: 2.0,
            step_size: 0.01,
            outputs: vec![
                "un_north",
                "vn_north",
                "un[6]",
                "vn[6]",
                "un[11]",
                "vn[11]",
                "strain_energy",
                "kinetic_energy",
            ],
            input: Some(PressurePulse {
                dp: 0.2,
                times: vec![0.0, 0.25, 0.75, 1.0, 2.0],
                amps: vec![0.0, 1.0, 1.0, 0.0, 0.0],
                shape: falling_to_the_edge,
                shape_text: "1 - 0.5 (i - 1)/(n - 1), from 1 on the axis to 0.5 at the edge",
            }),
            about: "The Duncan & Zhang spring-backed membrane (M* = K* = 2, T* = 0, radius 2.5, \
                    21 nodes) alone, loaded by a pressure pulse on its wetted nodes from \
                    bubble_membrane_in.csv.",
        },
        Entry {
            kind: Kind::Fe,
            scene_file: "scenes/compliant_sphere.toml",
            scene_text: include_str!("../../../scenes/compliant_sphere.toml"),
            overrides: set(&["time.t_end=1.0", "output.profile_times=[0.5]"]),
            stop_time: 1.0,
            step_size: 0.01,
            outputs: vec![
                "un_north",
                "vn_north",
                "un_south",
                "vn_south",
                "un[31]",
                "vn[31]",
                "strain_energy",
                "kinetic_energy",
            ],
            input: Some(PressurePulse {
                dp: 0.1,
                times: vec![0.0, 0.1, 0.6, 0.7, 1.0],
                amps: vec![0.0, 1.0, 1.0, 0.0, 0.0],
                shape: uniform_with_p2,
                shape_text: "1 + 0.5 cos(2 theta_i), theta_i = pi (i - 1)/(n - 1) from the north \
                             pole: breathing plus a P2 load, no net vertical force",
            }),
            about: "The axisymmetric finite-element steel-like shell of compliant_sphere \
                    (R_s = 4, t_s = 0.075, E = 10000, nu = 0.3, M* = 226, 60 x 1 quadrilaterals, \
                    generalised-alpha rho_inf = 0.5) alone, loaded by a pressure pulse on its 61 \
                    wetted nodes from bubble_structure_in.csv.",
        },
    ]
}

/// Shortest round-trip text of a finite number (a C floating-point literal).
fn num(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 {
        "0.0".into()
    } else if (1e-4..1e15).contains(&a) {
        let s = format!("{x}");
        if s.contains('.') {
            s
        } else {
            s + ".0"
        }
    } else {
        format!("{x:e}")
    }
}

/// A table of the cross-check CSV format: quoted names, time first.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    /// The CSV text; with `arrays` (FMI 3.0) the columns `base[1]..base[n]` of one array are one
    /// column `base` whose cells hold the n values separated by spaces (the cross-check format of
    /// an array variable, as fmpy's `read_csv` reads it).
    fn to_csv(&self, arrays: bool) -> anyhow::Result<String> {
        let groups = column_groups(&self.names, arrays);
        let mut s = String::new();
        let head: Vec<String> = groups.iter().map(|(n, _)| format!("\"{n}\"")).collect();
        let _ = writeln!(s, "{}", head.join(","));
        for r in &self.rows {
            if let Some(bad) = r.iter().find(|v| !v.is_finite()) {
                bail!("non-finite value {bad} in a CSV row at t = {}", r[0]);
            }
            let cells: Vec<String> = groups
                .iter()
                .map(|(_, cols)| joined(cols.clone().map(|c| r[c]), " ", num))
                .collect();
            let _ = writeln!(s, "{}", cells.join(","));
        }
        Ok(s)
    }
}

/// The CSV columns of `names`: each name alone, or (`arrays`) the runs `base[1]..base[n]`
/// joined into one column `base`; (column name, the indices it holds).
fn column_groups(names: &[String], arrays: bool) -> Vec<(String, std::ops::Range<usize>)> {
    let element = |n: &str| -> Option<(String, usize)> {
        let (base, rest) = n.split_once('[')?;
        Some((base.to_owned(), rest.strip_suffix(']')?.parse().ok()?))
    };
    let mut out: Vec<(String, std::ops::Range<usize>)> = Vec::new();
    for (i, n) in names.iter().enumerate() {
        match (arrays, element(n), out.last_mut()) {
            (true, Some((base, k)), Some((last, range)))
                if *last == base && k == range.len() + 1 && range.end == i =>
            {
                range.end = i + 1;
            }
            (true, Some((base, 1)), _) => out.push((base, i..i + 1)),
            _ => out.push((n.clone(), i..i + 1)),
        }
    }
    out
}

/// The input table of a pulse on `n` nodes.
pub fn input_table(pulse: &PressurePulse, n: usize, p_inf: f64) -> Table {
    let mut names = vec!["time".to_string()];
    names.extend((1..=n).map(|i| format!("p[{i}]")));
    let rows = pulse
        .times
        .iter()
        .zip(&pulse.amps)
        .map(|(&t, &a)| {
            let mut r = vec![t];
            r.extend((0..n).map(|k| p_inf + pulse.dp * (pulse.shape)(k, n) * a));
            // What a reader parses back from the text is what the reference uses.
            r.iter()
                .map(|v| num(*v).parse::<f64>().expect("own number format"))
                .collect()
        })
        .collect();
    Table { names, rows }
}

/// `math.isclose(a, b)` (relative 1e-9), as fmpy compares times.
fn isclose(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

/// Input values at `time` as fmpy's `Input.interpolate` computes them for continuous inputs
/// (strictly increasing times): first / last row held outside, else
/// `w0 v0 + w1 v1` with `w0 = (t1 - time)/(t1 - t0)`, `w1 = 1 - w0`.
pub fn interpolate(table: &Table, time: f64) -> Vec<f64> {
    let rows = &table.rows;
    let value = |r: &Vec<f64>| r[1..].to_vec();
    if rows.len() < 2 {
        return value(&rows[0]);
    }
    let i0 = rows.partition_point(|r| r[0] < time);
    if i0 == 0 {
        return value(&rows[0]);
    }
    if i0 == rows.len() {
        return value(&rows[rows.len() - 1]);
    }
    let (a, b) = (&rows[i0 - 1], &rows[i0]);
    let w0 = (b[0] - time) / (b[0] - a[0]);
    let w1 = 1.0 - w0;
    (1..a.len()).map(|j| w0 * a[j] + w1 * b[j]).collect()
}

fn participant(kind: Kind, res: &Path) -> Result<Box<dyn Participant>, ParticipantError> {
    Ok(match kind {
        Kind::Fluid => Box::new(Local::<fluid::fmu::FluidFmu>::from_resources(
            "bubble_fluid",
            res,
        )?),
        Kind::Fe => Box::new(Local::<structure::fmu::FeStructureFmu>::from_resources(
            "bubble_structure",
            res,
        )?),
        Kind::Membrane => Box::new(Local::<structure::fmu::MembraneFmu>::from_resources(
            "bubble_membrane",
            res,
        )?),
    })
}

/// The reference run of an entry (in-process, the host semantics of the module docs); returns
/// the `_ref.csv` table and the `_in.csv` table, if any.
pub fn reference(
    e: &Entry,
    scene: &scene::Scene,
    work: &Path,
    version: FmiVersion,
) -> anyhow::Result<(Table, Option<Table>)> {
    let res = work.join("resources");
    std::fs::create_dir_all(&res)?;
    std::fs::write(res.join(scene::RESOURCE_FILE), scene.to_toml_string())?;
    let mut p = participant(e.kind, &res)?;
    let n_in = count_indexed(p.as_ref(), "p");
    let input = match (&e.input, e.kind) {
        (Some(pulse), _) => Some(input_table(pulse, n_in, scene.fluid.p_inf)),
        (None, Kind::Fluid) => None,
        (None, _) => bail!("{}: a structure model needs a pressure input", e.model()),
    };
    if input.is_none() && count_indexed(p.as_ref(), "vn") > 0 && e.kind == Kind::Fluid {
        bail!(
            "{}: scene {} has interface inputs vn[i]; the layout's fluid model is the rigid one",
            e.model(),
            scene.case.name
        );
    }
    let in_vr: Vec<u32> = (1..=n_in)
        .map(|i| p.real_vr(&format!("p[{i}]")).expect("counted"))
        .collect();
    let outputs = outputs_of(e, p.as_ref(), version);
    let out_vr = outputs
        .iter()
        .map(|n| {
            p.real_vr(n)
                .with_context(|| format!("{}: no output {n}", e.model()))
        })
        .collect::<anyhow::Result<Vec<u32>>>()?;
    let apply = |p: &mut Box<dyn Participant>, t: f64| -> Result<(), ParticipantError> {
        match &input {
            Some(tab) => p.set_real(&in_vr, &interpolate(tab, t)),
            None => Ok(()),
        }
    };
    let (start, stop, h) = (0.0_f64, e.stop_time, e.step_size);
    let mut rows = Vec::new();
    let mut sample = |p: &mut Box<dyn Participant>, t: f64| -> Result<(), ParticipantError> {
        let mut v = vec![0.0; out_vr.len()];
        p.get_real(&out_vr, &mut v)?;
        let mut r = vec![t];
        r.extend(v);
        rows.push(r);
        Ok(())
    };
    p.enter_initialization(start, stop)?;
    apply(&mut p, start)?;
    p.exit_initialization()?;
    let mut time = start;
    sample(&mut p, time)?;
    let mut n_steps = 0u64;
    while !(time > stop || isclose(time, stop)) {
        let next_regular = start + (n_steps + 1) as f64 * h;
        let mut next = next_regular;
        if next > stop && !isclose(next, stop) {
            next = stop;
        }
        apply(&mut p, time)?;
        match p.do_step(time, next - time)? {
            StepOutcome::Complete => {}
            StepOutcome::Discard { last_time, reason } => bail!(
                "{}: the reference run discarded the step at t = {time} (last time {last_time}): {reason}; shorten StopTime",
                e.model()
            ),
        }
        time = next;
        sample(&mut p, time)?;
        if isclose(time, next_regular) {
            n_steps += 1;
        }
    }
    p.terminate()?;
    let mut names = vec!["time".to_string()];
    names.extend(outputs);
    Ok((Table { names, rows }, input))
}

/// The scalar names of an entry's outputs in `version`: FMI 2.0 reads the elements it names
/// (`un[6]`); FMI 3.0 has no variable for one element, so an element stands for its whole array
/// (`un[1]..un[n]`, one column `un` of `_ref.csv`), once.
fn outputs_of(e: &Entry, p: &dyn Participant, version: FmiVersion) -> Vec<String> {
    if version == FmiVersion::V2 {
        return e.outputs.iter().map(|s| s.to_string()).collect();
    }
    let mut bases: Vec<&str> = Vec::new();
    for o in &e.outputs {
        let base = o.split_once('[').map_or(*o, |(b, _)| b);
        if !bases.contains(&base) {
            bases.push(base);
        }
    }
    bases
        .into_iter()
        .flat_map(|b| match count_indexed(p, b) {
            0 => vec![b.to_owned()],
            n => (1..=n).map(|i| format!("{b}[{i}]")).collect(),
        })
        .collect()
}

/// The `_ref.csv` variables of an entry in `version` (FMI 3.0: arrays whole).
pub fn ref_variables(e: &Entry, version: FmiVersion) -> Vec<String> {
    let names: Vec<String> = e.outputs.iter().map(|s| s.to_string()).collect();
    let mut out: Vec<String> = Vec::new();
    for n in names {
        let v = match version {
            FmiVersion::V2 => n,
            FmiVersion::V3 => n.split_once('[').map_or(n.clone(), |(b, _)| b.to_owned()),
        };
        if !out.contains(&v) {
            out.push(v);
        }
    }
    out
}

fn readme(
    e: &Entry,
    scene: &scene::Scene,
    rows: usize,
    has_input: bool,
    version: FmiVersion,
) -> String {
    let m = e.model();
    let v = version.attribute();
    let variables = ref_variables(e, version);
    let mut s = String::new();
    let _ = writeln!(s, "# {m} ({})\n", scene.case.name);
    let _ = writeln!(s, "{}\n", e.about);
    let _ = writeln!(
        s,
        "Exported by bubble-cosim {VERSION} (FMI {v} Co-Simulation, linux64{}) with\n\n```\nbubble-cosim crosscheck-layout OUTDIR\n```\n",
        match version {
            FmiVersion::V2 => "",
            FmiVersion::V3 => "; the binary is in binaries/x86_64-linux/, and the interface is array variables: a CSV column of an array holds all its values, separated by spaces",
        }
    );
    let _ = writeln!(
        s,
        "Scene: `{}` of the bubble-cosim repository with {} (the effective scene is `resources/scene.toml` inside the FMU). All quantities are dimensionless (lengths by R_max, pressures by P_inf, time by R_max sqrt(rho/P_inf)).\n",
        e.scene_file,
        joined(e.overrides.iter(), ", ", |o| format!("`--set {o}`"))
    );
    let _ = writeln!(s, "## Files\n");
    let _ = writeln!(s, "- `{m}.fmu`: the FMU (modelIdentifier `{m}`); its DefaultExperiment is the one of `{m}_ref.opt`.");
    let _ = writeln!(
        s,
        "- `{m}_ref.opt`: StartTime 0, StopTime {}, StepSize {} (the communication step), RelTol {} (not used by the FMU).",
        num(e.stop_time),
        num(e.step_size),
        num(REL_TOL)
    );
    if let (true, Some(pulse)) = (has_input, &e.input) {
        let _ = writeln!(
            s,
            "- `{m}_in.csv`: the absolute pressure `p[i]` on every wetted node (FMI 3.0: the array `p`), p_inf + {} shape(i) a(t) with shape {} and a(t) piecewise linear through {}; linear interpolation between rows, the first and last rows held outside them.",
            num(pulse.dp),
            pulse.shape_text,
            joined(pulse.times.iter().zip(&pulse.amps), ", ", |(t, a)| format!("({}, {})", num(*t), num(*a)))
        );
    }
    let _ = writeln!(
        s,
        "- `{m}_ref.csv`: {rows} rows of {}.\n",
        joined(variables.iter(), ", ", |n| format!("`{n}`"))
    );
    let _ = writeln!(s, "## How the reference was computed\n");
    let _ = writeln!(
        s,
        "By the exporting tool: the model code the FMU's binary is built from, run in-process by bubble-cosim as a fixed-step FMI {v} CS host would run the FMU: Initialization Mode (start 0, stop StopTime) with the inputs at t = 0, a sample at t = 0, then for n = 0, 1, ...: the inputs at t_n (interpolated in the `_in.csv`), a step DoStep(t_n, t_(n+1) - t_n) with t_n = n StepSize, a sample at t_(n+1), up to StopTime. The structure models apply the pressure set at the start of a step as the load at its end (the report's lagged pressure)."
    );
    let _ = writeln!(s, "\nTo reproduce with FMPy:\n\n```");
    let input_arg = if has_input {
        format!(" --input-file {m}_in.csv")
    } else {
        String::new()
    };
    let _ = writeln!(
        s,
        "fmpy simulate {m}.fmu{input_arg} --output-interval {} --stop-time {} --output-variables {} --output-file {m}_out.csv",
        num(e.step_size),
        num(e.stop_time),
        joined(variables.iter(), " ", |n| format!("'{n}'"))
    );
    let _ = writeln!(s, "```\n");
    let _ = writeln!(
        s,
        "FMPy's result equals the reference to round-off (the check is `crosscheck/tests/test_xcheck.py` in the bubble-cosim repository)."
    );
    s
}

/// `items`, each written by `item`, joined with `sep`.
fn joined<T>(items: impl IntoIterator<Item = T>, sep: &str, item: impl Fn(T) -> String) -> String {
    items.into_iter().map(item).collect::<Vec<_>>().join(sep)
}

/// Write the layout into `out`; returns the model folders written. The version folder is
/// replaced as a whole (no stale files).
pub fn write_layout(out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let mut dirs = write_version(out, FmiVersion::V2)?;
    dirs.extend(write_version(out, FmiVersion::V3)?);
    Ok(dirs)
}

/// The layout of one FMI version: `OUT/fmus/<2.0|3.0>/cs/linux64/bubble-cosim/<version>/`.
fn write_version(out: &Path, version: FmiVersion) -> anyhow::Result<Vec<PathBuf>> {
    let base = out
        .join("fmus")
        .join(version.attribute())
        .join("cs")
        .join("linux64")
        .join(TOOL)
        .join(VERSION);
    if base.exists() {
        std::fs::remove_dir_all(&base).with_context(|| format!("removing {}", base.display()))?;
    }
    let work = std::env::temp_dir().join(format!(
        "bubble-cosim-xcheck-{}-{}",
        std::process::id(),
        version.attribute()
    ));
    let arrays = version == FmiVersion::V3;
    let mut dirs = Vec::new();
    let result = (|| -> anyhow::Result<()> {
        for e in entries() {
            let m = e.model();
            let scene = e.scene()?;
            let run = crate::plan::Plan::from_scene(scene.clone())
                .map_err(|x| anyhow::anyhow!("scene {}: {x}", scene.case.name))?;
            let plans = crate::pack::plan(&run);
            let plan = plans
                .iter()
                .find(|p| p.model_identifier == m)
                .with_context(|| format!("scene {} has no FMU {m}", scene.case.name))?;
            let de = plan.description.default_experiment;
            if de.stop_time != e.stop_time || de.step_size != e.step_size || de.start_time != 0.0 {
                bail!(
                    "{m}: DefaultExperiment (stop {}, step {}) differs from the _ref.opt (stop {}, step {})",
                    de.stop_time,
                    de.step_size,
                    e.stop_time,
                    e.step_size
                );
            }
            let dir = base.join(m);
            std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
            crate::pack::pack_one(&run, m, &dir.join(format!("{m}.fmu")), version)?;
            let (reference, input) = reference(&e, &scene, &work.join(m), version)
                .with_context(|| format!("reference run of {m}"))?;
            std::fs::write(dir.join(format!("{m}_ref.csv")), reference.to_csv(arrays)?)?;
            if let Some(inp) = &input {
                std::fs::write(dir.join(format!("{m}_in.csv")), inp.to_csv(arrays)?)?;
            }
            std::fs::write(
                dir.join(format!("{m}_ref.opt")),
                format!(
                    "StartTime, 0.0\nStopTime, {}\nStepSize, {}\nRelTol, {}\n",
                    num(e.stop_time),
                    num(e.step_size),
                    num(REL_TOL)
                ),
            )?;
            std::fs::write(
                dir.join("ReadMe.md"),
                readme(&e, &scene, reference.rows.len(), input.is_some(), version),
            )?;
            dirs.push(dir);
        }
        Ok(())
    })();
    let _ = std::fs::remove_dir_all(&work);
    result?;
    Ok(dirs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip() {
        for x in [
            0.0,
            1.1,
            -7.0 * 0.01,
            1e-7,
            1.0 / 3.0,
            12345.678,
            1e300,
            -2.5e-310,
        ] {
            assert_eq!(num(x).parse::<f64>().unwrap(), x, "{}", num(x));
        }
    }

    /// FMI 3.0's CSV joins an array's columns into one column of space-separated values;
    /// scalars, and FMI 2.0, keep one column a name.
    #[test]
    fn an_arrays_columns_become_one_column_in_fmi3() {
        let names: Vec<String> = ["time", "u_n", "p[1]", "p[2]", "p[3]", "e"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        let t = Table {
            names: names.clone(),
            rows: vec![vec![0.0, 1.5, 1.0, 2.0, 3.0, 0.25]],
        };
        assert_eq!(
            t.to_csv(true).unwrap(),
            "\"time\",\"u_n\",\"p\",\"e\"\n0.0,1.5,1.0 2.0 3.0,0.25\n"
        );
        assert_eq!(
            t.to_csv(false).unwrap(),
            "\"time\",\"u_n\",\"p[1]\",\"p[2]\",\"p[3]\",\"e\"\n0.0,1.5,1.0,2.0,3.0,0.25\n"
        );
        let g = column_groups(&names, true);
        assert_eq!(g[2], ("p".to_string(), 2..5));
    }

    #[test]
    fn interpolation_holds_outside_and_is_linear_inside() {
        let t = Table {
            names: vec!["time".into(), "p[1]".into()],
            rows: vec![vec![0.0, 1.0], vec![1.0, 3.0], vec![2.0, 3.0]],
        };
        assert_eq!(interpolate(&t, -1.0), vec![1.0]);
        assert_eq!(interpolate(&t, 0.0), vec![1.0]);
        assert_eq!(interpolate(&t, 0.25), vec![1.5]);
        assert_eq!(interpolate(&t, 1.0), vec![3.0]);
        assert_eq!(interpolate(&t, 5.0), vec![3.0]);
    }

    #[test]
    fn entries_are_one_per_model_identifier_and_valid_scenes() {
        let es = entries();
        let mut ids: Vec<_> = es.iter().map(|e| e.model()).collect();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), es.len());
        for e in &es {
            let s = e.scene().unwrap();
            assert!(s.time.t_end == e.stop_time, "{}", e.model());
            assert!((e.stop_time / e.step_size) < 1000.0);
            if let Some(p) = &e.input {
                assert!(p.times.windows(2).all(|w| w[1] > w[0]), "no input events");
                assert_eq!(*p.times.last().unwrap(), e.stop_time);
            }
        }
    }
}
