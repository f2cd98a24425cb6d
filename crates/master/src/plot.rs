//! PNG plots of a run (plotters): pole heights against time (the report's Fig. 15), the Kelvin
//! impulse and the jet speed against time, bubble
//! profiles with the structure outline (Fig. 16), structure pole velocity and displacement
//! (Figs. 17-19), interface velocity and pressure at r = 0 against pole separation (Figs. 6-7).

use crate::coupling::{Profile, Row, RunResult};
use fluid::fmu::FluidOutput;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use structure::fmu::StructureOutput;

type Series = (String, Vec<(f64, f64)>);

/// The one typeface of every plot, inside the binary: a copied or installed `bubble-cosim` draws
/// its text without fontconfig, FreeType or any system font (which old or minimal systems lack).
static SANS: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// A drawing area on a PNG file, with the embedded typeface registered first (plotters finds
/// fonts by family name; every style falls back to the normal face).
pub(crate) fn png(path: &Path, size: (u32, u32)) -> DrawingArea<BitMapBackend<'_>, Shift> {
    register_fonts();
    BitMapBackend::new(path, size).into_drawing_area()
}

/// Register the embedded typeface as every family plotters may ask for (once per process).
pub(crate) fn register_fonts() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        for family in ["sans-serif", "serif", "monospace"] {
            // the font is a valid TrueType file (checked by the plot tests); a failure here would
            // show as a drawing error naming the family
            let _ = plotters::style::register_font(family, FontStyle::Normal, SANS);
        }
    });
}

/// A sweep plot's series: its label and `(x, y, measured)` points.
pub(crate) type MarkedSeries = (String, Vec<(f64, f64, bool)>);

fn range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if lo > hi {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-12 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

const COLORS: [RGBColor; 6] = [BLUE, RED, GREEN, MAGENTA, CYAN, BLACK];

fn line_plot(
    path: &Path,
    title: &str,
    xl: &str,
    yl: &str,
    series: &[Series],
) -> Result<(), String> {
    let marked: Vec<MarkedSeries> = series
        .iter()
        .map(|(n, pts)| (n.clone(), pts.iter().map(|&(x, y)| (x, y, true)).collect()))
        .collect();
    series_plot(path, title, xl, yl, &marked, false)
}

/// A sweep's field against an axis: one line with markers per series, a filled marker for a
/// measured value and a hollow one for a projected value (`false`: the run stopped before the
/// collapse and its collapse values are projections).
pub(crate) fn sweep_plot(
    path: &Path,
    title: &str,
    xl: &str,
    yl: &str,
    series: &[MarkedSeries],
) -> Result<(), String> {
    series_plot(path, title, xl, yl, series, true)
}

/// Line series in one PNG, with markers (filled: measured, hollow: projected) when `markers`.
fn series_plot(
    path: &Path,
    title: &str,
    xl: &str,
    yl: &str,
    series: &[MarkedSeries],
    markers: bool,
) -> Result<(), String> {
    let root = png(path, (900, 600));
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (x0, x1) = range(series.iter().flat_map(|s| s.1.iter().map(|p| p.0)));
    let (y0, y1) = range(series.iter().flat_map(|s| s.1.iter().map(|p| p.1)));
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(xl)
        .y_desc(yl)
        .draw()
        .map_err(|e| e.to_string())?;
    for (k, (name, pts)) in series.iter().enumerate() {
        let c = COLORS[k % COLORS.len()];
        chart
            .draw_series(LineSeries::new(
                pts.iter().map(|p| (p.0, p.1)),
                c.stroke_width(2),
            ))
            .map_err(|e| e.to_string())?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        if markers {
            chart
                .draw_series(pts.iter().map(|&(x, y, measured)| {
                    let style = if measured {
                        c.filled()
                    } else {
                        c.stroke_width(2)
                    };
                    Circle::new((x, y), 5, style)
                }))
                .map_err(|e| e.to_string())?;
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}

fn profile_plot(
    path: &Path,
    title: &str,
    profiles: &[Profile],
    outline: &(Vec<f64>, Vec<f64>),
) -> Result<(), String> {
    let root = png(path, (800, 800));
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let rmax = profiles
        .iter()
        .flat_map(|p| p.r.iter().copied())
        .fold(0.0f64, f64::max)
        .max(0.1);
    let (z0, z1) = range(profiles.iter().flat_map(|p| p.z.iter().copied()));
    // Equal scales: a square window around the bubble, reaching down to just below the top of
    // the structure (the outline is clipped to the window).
    let zlo_data = if outline.1.is_empty() {
        z0
    } else {
        let top = outline.1.iter().copied().fold(f64::MIN, f64::max);
        z0.min(top - 0.15 * (z1 - z0))
    };
    let half = (rmax * 1.25).max(0.55 * (z1 - zlo_data));
    let zc = 0.5 * (zlo_data + z1);
    let zlo = zc - half;
    let span = 2.0 * half;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(-half..half, zlo..zlo + span)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc("r")
        .y_desc("z")
        .draw()
        .map_err(|e| e.to_string())?;
    if !outline.0.is_empty() {
        let pts: Vec<(f64, f64)> = outline
            .0
            .iter()
            .zip(&outline.1)
            .rev()
            .map(|(r, z)| (-r, *z))
            .chain(outline.0.iter().zip(&outline.1).map(|(r, z)| (*r, *z)))
            .collect();
        chart
            .draw_series(LineSeries::new(pts, BLACK.stroke_width(3)))
            .map_err(|e| e.to_string())?
            .label("structure (undisturbed)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(3)));
    }
    for (k, p) in profiles.iter().enumerate() {
        let c = Palette99::pick(k).to_rgba();
        let pts: Vec<(f64, f64)> =
            p.r.iter()
                .zip(&p.z)
                .map(|(r, z)| (*r, *z))
                .chain(p.r.iter().zip(&p.z).rev().map(|(r, z)| (-r, *z)))
                .collect();
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(2)))
            .map_err(|e| e.to_string())?
            .label(format!("t = {:.4}", p.t))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}

fn series(rows: &[&Row], name: &str, f: impl Fn(&Row) -> f64) -> Series {
    (name.to_string(), rows.iter().map(|r| (r.t, f(r))).collect())
}

/// The plots of one run into `dir`: the files written and the problems met, in order.
struct Plots<'a> {
    dir: &'a Path,
    case: &'a str,
    written: Vec<PathBuf>,
    problems: Vec<String>,
}

impl Plots<'_> {
    /// Record the outcome of drawing `file`.
    fn emit(&mut self, file: &str, r: Result<(), String>) {
        match r {
            Ok(()) => self.written.push(self.dir.join(file)),
            Err(e) => self.problems.push(format!("{file}: {e}")),
        }
    }

    /// `file`: `series` against t, titled "{case}: {title}", with the y axis `y`.
    fn over_t(&mut self, file: &str, title: &str, y: &str, series: &[Series]) {
        let r = line_plot(
            &self.dir.join(file),
            &format!("{}: {title}", self.case),
            "t",
            y,
            series,
        );
        self.emit(file, r);
    }
}

/// Write every plot that applies to the run; returns the files written. A plot that cannot be
/// drawn (e.g. no font on the machine) is reported, not fatal: the CSV files hold the data.
pub fn write_all(
    dir: &Path,
    case: &str,
    res: &RunResult,
    outline: &(Vec<f64>, Vec<f64>),
) -> (Vec<PathBuf>, Vec<String>) {
    let rows: Vec<&Row> = std::iter::once(&res.initial).chain(&res.rows).collect();
    let mut plots = Plots {
        dir,
        case,
        written: Vec::new(),
        problems: Vec::new(),
    };
    let (zn, zs) = (FluidOutput::ZNorth.index(), FluidOutput::ZSouth.index());
    plots.over_t(
        "poles.png",
        "heights of the bubble poles",
        "z",
        &[
            series(&rows, "north pole", |r| r.fluid[zn]),
            series(&rows, "south pole", |r| r.fluid[zs]),
        ],
    );
    let (ki, js) = (
        FluidOutput::KelvinImpulseZ.index(),
        FluidOutput::JetSpeed.index(),
    );
    plots.over_t(
        "kelvin_impulse.png",
        "Kelvin impulse of the bubble (positive up)",
        "I_z = rho int phi n_z dS",
        &[series(&rows, "Kelvin impulse I_z", |r| r.fluid[ki])],
    );
    plots.over_t(
        "jet_speed.png",
        "speed of the pole leading the collapse",
        "max(-w_north, w_south, 0)",
        &[series(&rows, "jet speed", |r| r.fluid[js])],
    );
    let re = FluidOutput::REq.index();
    plots.over_t(
        "radius.png",
        "equivalent radius",
        "R_eq",
        &[series(&rows, "R_eq = (3V/4pi)^(1/3)", |r| r.fluid[re])],
    );
    plots.emit(
        "profiles.png",
        profile_plot(
            &dir.join("profiles.png"),
            &format!("{case}: bubble profiles"),
            &res.profiles,
            outline,
        ),
    );
    if !res.initial.structure.is_empty() {
        let (vn, vs, un, us) = (
            StructureOutput::VnNorth.index(),
            StructureOutput::VnSouth.index(),
            StructureOutput::UnNorth.index(),
            StructureOutput::UnSouth.index(),
        );
        let (u0, u1) = (res.initial.structure[un], res.initial.structure[us]);
        plots.over_t(
            "structure_velocity.png",
            "structure normal velocity (positive into the fluid)",
            "vn",
            &[
                series(&rows, "first interface node (north pole / axis)", |r| {
                    r.structure[vn]
                }),
                series(&rows, "last interface node (south pole / edge)", |r| {
                    r.structure[vs]
                }),
            ],
        );
        plots.over_t(
            "structure_displacement.png",
            "structure normal displacement beyond the preload",
            "un - un(0)",
            &[
                series(&rows, "first interface node", |r| r.structure[un] - u0),
                series(&rows, "last interface node", |r| r.structure[us] - u1),
            ],
        );
    }
    if let Some((p0, _)) = res.initial.p_first_last {
        let sep0 = res.initial.fluid[zn] - res.initial.fluid[zs];
        let _ = p0;
        let pts: Vec<(f64, f64)> = rows
            .iter()
            .filter_map(|r| {
                r.p_first_last
                    .map(|(p, _)| ((r.fluid[zn] - r.fluid[zs]) / sep0, p))
            })
            .collect();
        plots.emit(
            "interface_pressure.png",
            line_plot(
                &dir.join("interface_pressure.png"),
                &format!("{case}: pressure at the first interface node vs pole separation"),
                "(z_north - z_south) / initial",
                "p",
                &[("p at r = 0 / north pole".into(), pts)],
            ),
        );
    }
    (plots.written, plots.problems)
}

/// `interface_loads.png`: the peak (and lowest) pressure and the pressure impulse of each
/// interface node against its arc length from the first node (the axis of a patch, the north
/// pole of a sphere), one chart above the other.
pub fn interface_loads(
    path: &Path,
    case: &str,
    loads: &[crate::loads::NodeLoad],
    p_inf: f64,
) -> Result<(), String> {
    let root = png(path, (900, 900));
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (top, bottom) = root.split_vertically(450);
    let s_of = |f: fn(&crate::loads::NodeLoad) -> f64| -> Vec<(f64, f64)> {
        loads.iter().map(|l| (l.s, f(l))).collect()
    };
    let panels: [(&_, String, &str, Vec<Series>); 2] = [
        (
            &top,
            format!("{case}: pressure on the structure (p_inf = {p_inf})"),
            "p",
            vec![
                ("peak pressure".into(), s_of(|l| l.p_peak)),
                ("lowest pressure".into(), s_of(|l| l.p_min)),
            ],
        ),
        (
            &bottom,
            format!("{case}: pressure impulse"),
            "integral (p - p_inf) dt",
            vec![("pressure impulse".into(), s_of(|l| l.impulse))],
        ),
    ];
    for (area, title, yl, series) in panels {
        let (x0, x1) = range(series.iter().flat_map(|s| s.1.iter().map(|p| p.0)));
        let (y0, y1) = range(series.iter().flat_map(|s| s.1.iter().map(|p| p.1)));
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 22))
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc("arc length from the first interface node (axis / north pole)")
            .y_desc(yl)
            .draw()
            .map_err(|e| e.to_string())?;
        for (k, (name, pts)) in series.iter().enumerate() {
            let c = COLORS[k % COLORS.len()];
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled())))
                .map_err(|e| e.to_string())?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())
}
