//! `bubble-cosim`: run, pack and check scenes (docs/ARCHITECTURE.md, "The command-line contract").

/// `eprintln!` that does not panic when stderr cannot be written (`2>/dev/full`, a closed
/// pipe): a message that cannot be shown is dropped, and the exit status still tells the outcome.
/// Defined before the modules, so it is the `eprintln!` of every one of them.
macro_rules! eprintln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($t)*);
    }};
}

mod cli;

use clap::{Parser, Subcommand};
use cli::{say, Failure};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "bubble-cosim",
    version,
    about = "Coupled BEM bubble / FE structure co-simulation with FMI 2.0 and 3.0 FMUs"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run a scene: pack its FMUs, couple them, write summary.json, history.csv, profiles.csv and plots.
    Run {
        scene: PathBuf,
        /// Override any scene key: --set bubble.z0=2.0 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// A named resolution: draft, standard or fine (as `--set numerics.preset=NAME`; keys in the
        /// scene or given by --set win over it; docs/ACCURACY.md).
        #[arg(long, value_name = "NAME")]
        preset: Option<String>,
        /// Output folder (default `out/<case name>`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Link the models in-process instead of loading the packed FMUs (same results to round-off).
        #[arg(long)]
        in_process: bool,
        /// Use FMUs already packed in this folder instead of packing them.
        #[arg(long, value_name = "DIR", conflicts_with = "in_process")]
        fmus: Option<PathBuf>,
        /// No plots.
        #[arg(long)]
        no_plots: bool,
        /// Write the ParaView time series into OUT/vtk/ (as `output.vtk = true`).
        #[arg(long)]
        vtk: bool,
        /// Also run two coarser levels (panels / sqrt 2, steps x sqrt 2, each) into
        /// OUT/error_estimate/ and write Richardson estimates of the error of the collapse
        /// time and height and of R_max and R_min into summary.json.
        #[arg(long)]
        estimate_error: bool,
        /// The FMI version of the FMUs the run packs: 2 (default) or 3 (FMI 3.0 Co-Simulation,
        /// array interface variables; docs/FMI_HOSTS.md). FMUs given by --fmus are loaded in the
        /// version each declares.
        #[arg(long = "fmi-version", value_name = "2|3", default_value = "2", value_parser = cli::parse_fmi_version)]
        fmi_version: fmi2_slave::description::FmiVersion,
    },
    /// Write the scene's FMUs (and an SSP file of the coupled system) into a folder.
    Pack {
        scene: PathBuf,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// A named resolution: draft, standard or fine (as `--set numerics.preset=NAME`; keys in the
        /// scene or given by --set win over it; docs/ACCURACY.md).
        #[arg(long, value_name = "NAME")]
        preset: Option<String>,
        #[arg(long)]
        out: PathBuf,
        /// 2 (default): FMI 2.0 FMUs and an SSP of a coupled scene; 3: FMI 3.0 FMUs (array
        /// interface variables, no SSP: docs/FMI_HOSTS.md).
        #[arg(long = "fmi-version", value_name = "2|3", default_value = "2", value_parser = cli::parse_fmi_version)]
        fmi_version: fmi2_slave::description::FmiVersion,
    },
    /// Couple any two FMUs by a pair file (coupling-scheme experiments): write history.csv and
    /// summary.json.
    Couple {
        pair: PathBuf,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Output folder (default `out/<pair name>`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Resolve the pair file's relative FMU paths in this folder instead of the file's own.
        #[arg(long, value_name = "DIR")]
        fmus: Option<PathBuf>,
    },
    /// Run a sweep file: every case (a base scene with --set overrides) validated first, then run
    /// in parallel child processes; writes sweep.csv and plots of each field against each axis.
    /// Cases already run (same effective scene) are not run again.
    Sweep {
        file: PathBuf,
        /// Output folder (default `out/<sweep name>`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Cases run at once (default: the number of cores); each gets cores / jobs assembly
        /// threads.
        #[arg(long)]
        jobs: Option<usize>,
        /// Print the validated plan (cases, ids, run arguments) as JSON and run nothing.
        #[arg(long, conflicts_with = "gather")]
        plan: bool,
        /// Only write sweep.csv and the plots from the cases run so far.
        #[arg(long)]
        gather: bool,
    },
    /// Draw OUTDIR/animation.gif (bubble profiles and the deformed structure over time) from
    /// the OUTDIR/frames.csv of a run with `output.animation = true`.
    Animate { dir: PathBuf },
    /// Print the keys each `numerics.preset` fills in, for each boundary kind.
    Presets {
        /// As JSON: preset -> boundary kind -> [[key, value], ...].
        #[arg(long)]
        json: bool,
    },
    /// Validate a scene and print what a run would instantiate.
    Check {
        scene: PathBuf,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// A named resolution: draft, standard or fine (as `--set numerics.preset=NAME`; keys in the
        /// scene or given by --set win over it; docs/ACCURACY.md).
        #[arg(long, value_name = "NAME")]
        preset: Option<String>,
    },
    /// Write the FMI Cross-Check layout of our FMUs into `OUT/fmus/2.0/cs/linux64/bubble-cosim/VERSION/`.
    CrosscheckLayout { out: PathBuf },
}

fn main() -> ExitCode {
    // FMU and model messages arrive through the `log` crate: warnings and errors to stderr.
    struct Stderr;
    impl log::Log for Stderr {
        fn enabled(&self, m: &log::Metadata) -> bool {
            m.level() <= log::Level::Warn
        }
        fn log(&self, r: &log::Record) {
            if self.enabled(r.metadata()) {
                eprintln!("{} [{}] {}", r.level(), r.target(), r.args());
            }
        }
        fn flush(&self) {}
    }
    static LOGGER: master::fmu::CapturingLogger<Stderr> =
        master::fmu::CapturingLogger { inner: Stderr };
    let _ = log::set_logger(&LOGGER).map(|()| log::set_max_level(log::LevelFilter::Warn));

    let cli = Cli::parse();
    let result = match cli.cmd {
        Cmd::Run {
            scene,
            mut set,
            preset,
            out,
            in_process,
            fmus,
            no_plots,
            vtk,
            estimate_error,
            fmi_version,
        } => {
            let set = cli::with_preset(&mut set, preset);
            cli::run::run(
                &scene,
                set,
                cli::run::RunOptions {
                    out,
                    in_process,
                    fmus,
                    no_plots,
                    vtk,
                    estimate_error,
                    fmi_version,
                },
            )
        }
        Cmd::Animate { dir } => match master::animate::animate_dir(&dir) {
            Ok((n, scale)) => {
                say!(
                    "wrote {}: {n} frames, structure displacement scaled by {scale:.4e}",
                    dir.join("animation.gif").display()
                );
                Ok(())
            }
            Err(e) => Err(Failure::Scene(e)),
        },
        Cmd::Pack {
            scene,
            mut set,
            preset,
            out,
            fmi_version,
        } => cli::pack(
            &scene,
            cli::with_preset(&mut set, preset),
            &out,
            fmi_version,
        ),
        Cmd::Couple {
            pair,
            set,
            out,
            fmus,
        } => cli::couple::couple(&pair, &set, out, fmus),
        Cmd::Sweep {
            file,
            out,
            jobs,
            plan,
            gather,
        } => cli::sweep::sweep(&file, out, jobs, plan, gather),
        Cmd::Check {
            scene,
            mut set,
            preset,
        } => cli::check(&scene, cli::with_preset(&mut set, preset)),
        Cmd::Presets { json } => {
            cli::print_presets(json);
            Ok(())
        }
        // a file where the layout's folder is asked for is the user's to fix (exit 2)
        Cmd::CrosscheckLayout { out } if out.exists() && !out.is_dir() => {
            Err(Failure::Scene(format!(
            "{}: is a file, not a folder: crosscheck-layout writes OUT/fmus/2.0/cs/linux64/... (and fmus/3.0/...) \
             (give a folder, new or existing)",
            out.display()
        )))
        }
        Cmd::CrosscheckLayout { out } => master::xcheck::write_layout(&out)
            .map(|dirs| dirs.iter().for_each(|d| say!("{}", d.display())))
            .map_err(Failure::from),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Scene(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
        Err(Failure::NotConverged(m)) => {
            eprintln!("not converged: {m}; the outputs hold the last valid state and the collapse values are projected");
            ExitCode::from(3)
        }
        Err(Failure::Interrupted(sig)) => ExitCode::from((128 + sig) as u8),
        Err(Failure::Run(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
