//! The load on the structure: per interface node the peak pressure and its time, the lowest
//! pressure, the pressure impulse `integral (p - p_inf) dt` and the peak normal displacement
//! (beyond the preload) and velocity, written to `interface_loads.csv` and plotted against the
//! arc length from the first interface node (the axis of a patch, the north pole of a sphere).
//!
//! The values are on the fluid's interface nodes: the pressure the fluid computed there, the
//! structure's `un`, `vn` mapped onto them by the run's arc-length map (the FMU outputs of both
//! participants, so the FMU and the in-process path record the same numbers). The time integral
//! is the trapezoidal rule over the recorded steps; a peak is the largest recorded value (no
//! interpolation between steps).

use crate::coupling::{Row, RunResult};
use crate::participant::{real_vrs, ParticipantError};
use crate::system::{names, System};
use std::io::Write;
use std::path::Path;

/// The interface fields of one recorded state, on the fluid's interface nodes.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InterfaceSample {
    /// Absolute pressure.
    pub p: Vec<f64>,
    /// Structure normal displacement (preload included), positive into the fluid.
    pub un: Vec<f64>,
    /// Structure normal velocity, positive into the fluid.
    pub vn: Vec<f64>,
}

/// Read the interface fields of the current state (`None` without a structure).
pub fn sample(sys: &mut System) -> Result<Option<InterfaceSample>, ParticipantError> {
    let nf = sys.n_fluid_if;
    let Some(s) = sys.structure.as_mut() else {
        return Ok(None);
    };
    if nf == 0 {
        return Ok(None);
    }
    let mut out = InterfaceSample {
        p: vec![0.0; nf],
        un: vec![0.0; nf],
        vn: vec![0.0; nf],
    };
    sys.fluid.get_real(&sys.fluid_p_vr, &mut out.p)?;
    let mut v = vec![0.0; s.n];
    s.participant.get_real(&s.un_vr, &mut v)?;
    s.structure_to_fluid.apply(&v, &mut out.un);
    s.participant.get_real(&s.vn_vr, &mut v)?;
    s.structure_to_fluid.apply(&v, &mut out.vn);
    Ok(Some(out))
}

/// The fluid's interface nodes `(r_if, z_if)` (calculated parameters of the fluid).
pub fn fluid_interface_nodes(sys: &mut System) -> Result<(Vec<f64>, Vec<f64>), ParticipantError> {
    let n = sys.n_fluid_if;
    let mut out = (vec![0.0; n], vec![0.0; n]);
    let r_vr = real_vrs(sys.fluid.as_ref(), &names::indexed("r_if", n))?;
    let z_vr = real_vrs(sys.fluid.as_ref(), &names::indexed("z_if", n))?;
    sys.fluid.get_real(&r_vr, &mut out.0)?;
    sys.fluid.get_real(&z_vr, &mut out.1)?;
    Ok(out)
}

/// The load history of one interface node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeLoad {
    /// Arc length from the first interface node along the undisturbed interface.
    pub s: f64,
    pub r: f64,
    pub z: f64,
    /// Largest pressure and its time.
    pub p_peak: f64,
    pub t_p_peak: f64,
    /// Smallest pressure and its time.
    pub p_min: f64,
    pub t_p_min: f64,
    /// `integral (p - p_inf) dt` over the run.
    pub impulse: f64,
    /// The normal displacement beyond the preload (`un - un(0)`) of largest magnitude, signed,
    /// and its time.
    pub un_peak: f64,
    pub t_un_peak: f64,
    /// The normal velocity of largest magnitude, signed, and its time.
    pub vn_peak: f64,
    pub t_vn_peak: f64,
}

/// The loads of a run, one per fluid interface node (empty without a structure).
pub fn interface_loads(res: &RunResult, r_if: &[f64], z_if: &[f64], p_inf: f64) -> Vec<NodeLoad> {
    let rows: Vec<(&Row, &InterfaceSample)> = std::iter::once(&res.initial)
        .chain(&res.rows)
        .filter_map(|r| r.interface.as_ref().map(|s| (r, s)))
        .collect();
    let Some((first, s0)) = rows.first().copied() else {
        return Vec::new();
    };
    let n = s0.p.len().min(r_if.len()).min(z_if.len());
    let mut arc = 0.0;
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        if i > 0 {
            arc += (r_if[i] - r_if[i - 1]).hypot(z_if[i] - z_if[i - 1]);
        }
        let mut l = NodeLoad {
            s: arc,
            r: r_if[i],
            z: z_if[i],
            p_peak: s0.p[i],
            t_p_peak: first.t,
            p_min: s0.p[i],
            t_p_min: first.t,
            impulse: 0.0,
            un_peak: 0.0,
            t_un_peak: first.t,
            vn_peak: s0.vn[i],
            t_vn_peak: first.t,
        };
        let u0 = s0.un[i];
        for w in rows.windows(2) {
            let ((ra, a), (rb, b)) = (w[0], w[1]);
            l.impulse += 0.5 * (rb.t - ra.t) * (a.p[i] + b.p[i] - 2.0 * p_inf);
        }
        for &(r, x) in &rows {
            if x.p[i] > l.p_peak {
                (l.p_peak, l.t_p_peak) = (x.p[i], r.t);
            }
            if x.p[i] < l.p_min {
                (l.p_min, l.t_p_min) = (x.p[i], r.t);
            }
            let du = x.un[i] - u0;
            if du.abs() > l.un_peak.abs() {
                (l.un_peak, l.t_un_peak) = (du, r.t);
            }
            if x.vn[i].abs() > l.vn_peak.abs() {
                (l.vn_peak, l.t_vn_peak) = (x.vn[i], r.t);
            }
        }
        out.push(l);
    }
    out
}

/// The loads of a finished run with a structure: `interface_loads.csv` and, with `plots`,
/// `interface_loads.png` in `dir`. Returns the loads (empty without a structure: nothing is
/// written) and a plot that could not be drawn, as a message.
pub fn write_all(
    dir: &Path,
    case: &str,
    res: &RunResult,
    sys: &mut System,
    plots: bool,
) -> anyhow::Result<(Vec<NodeLoad>, Option<String>)> {
    if sys.structure.is_none() || sys.n_fluid_if == 0 {
        return Ok((Vec::new(), None));
    }
    let (r, z) = fluid_interface_nodes(sys)?;
    let loads = interface_loads(res, &r, &z, sys.p_inf);
    write_csv(&dir.join("interface_loads.csv"), &loads)
        .map_err(|e| anyhow::anyhow!("writing interface_loads.csv: {e}"))?;
    let problem = if plots {
        crate::plot::interface_loads(&dir.join("interface_loads.png"), case, &loads, sys.p_inf)
            .err()
            .map(|e| format!("interface_loads.png: {e}"))
    } else {
        None
    };
    Ok((loads, problem))
}

/// The peak von Mises stress of every element of a finite-element structure over a run (the
/// structure FMU's `von_mises[e]` outputs, read after every step), with its time.
pub struct StressPeaks {
    vr: Vec<u32>,
    centroid: Vec<(f64, f64)>,
    buf: Vec<f64>,
    pub peak: Vec<f64>,
    pub t_peak: Vec<f64>,
}

impl StressPeaks {
    /// For the system of `plan` (`None` without a finite-element structure), on the mesh of the
    /// plan's structure configuration.
    pub fn new(plan: &crate::plan::Plan, sys: &System) -> anyhow::Result<Option<StressPeaks>> {
        let (Some(mesh), Some(s)) = (plan.fe_mesh(), sys.structure.as_ref()) else {
            return Ok(None);
        };
        let n = mesh.elements.len();
        let vr = real_vrs(s.participant.as_ref(), &names::indexed("von_mises", n))?;
        let centroid = mesh
            .elements
            .iter()
            .map(|el| {
                let c = |x: &[f64]| el.iter().map(|&v| x[v]).sum::<f64>() / 4.0;
                (c(&mesh.r), c(&mesh.z))
            })
            .collect();
        Ok(Some(StressPeaks {
            vr,
            centroid,
            buf: vec![0.0; n],
            peak: vec![f64::NEG_INFINITY; n],
            t_peak: vec![0.0; n],
        }))
    }

    /// Note the stresses of the state of time `t`.
    pub fn record(&mut self, sys: &mut System, t: f64) -> Result<(), ParticipantError> {
        if let Some(s) = sys.structure.as_mut() {
            s.participant.get_real(&self.vr, &mut self.buf)?;
            for (e, &v) in self.buf.iter().enumerate() {
                if v > self.peak[e] {
                    (self.peak[e], self.t_peak[e]) = (v, t);
                }
            }
        }
        Ok(())
    }

    /// Write `element_stress.csv`: element, centroid r and z, peak von Mises stress, its time.
    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        let mut f = Vec::new();
        writeln!(f, "element,r,z,von_mises_peak,t_von_mises_peak")?;
        for (e, ((r, z), (p, t))) in self
            .centroid
            .iter()
            .zip(self.peak.iter().zip(&self.t_peak))
            .enumerate()
        {
            writeln!(f, "{},{r:.12e},{z:.12e},{p:.12e},{t:.12e}", e + 1)?;
        }
        crate::output::write_atomic(path, &f)
    }
}

/// Write `interface_loads.csv`: one row per fluid interface node.
pub fn write_csv(path: &Path, loads: &[NodeLoad]) -> std::io::Result<()> {
    let mut f = Vec::new();
    writeln!(
        f,
        "node,s,r,z,p_peak,t_p_peak,p_min,t_p_min,pressure_impulse,un_peak,t_un_peak,vn_peak,t_vn_peak"
    )?;
    for (i, l) in loads.iter().enumerate() {
        let v = [
            l.s,
            l.r,
            l.z,
            l.p_peak,
            l.t_p_peak,
            l.p_min,
            l.t_p_min,
            l.impulse,
            l.un_peak,
            l.t_un_peak,
            l.vn_peak,
            l.t_vn_peak,
        ];
        let cells: Vec<String> = v.iter().map(|x| format!("{x:.12e}")).collect();
        writeln!(f, "{},{}", i + 1, cells.join(","))?;
    }
    crate::output::write_atomic(path, &f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coupling::EndReason;

    fn row(t: f64, p: Vec<f64>, un: Vec<f64>, vn: Vec<f64>) -> Row {
        Row {
            t,
            interface: Some(InterfaceSample { p, un, vn }),
            ..Row::default()
        }
    }

    /// A pressure pulse p = p_inf + t (0.8 - t) on node 1 (impulse 1/15 by the exact integral;
    /// the trapezoidal rule on 5 steps: 1/15 - 1/150), a constant gauge pressure on node 2.
    #[test]
    fn peaks_times_and_impulse_per_node() {
        let p_inf = 2.0;
        let ts = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0];
        let rows: Vec<Row> = ts
            .iter()
            .map(|&t| {
                row(
                    t,
                    vec![p_inf + t * (0.8 - t), p_inf - 0.5],
                    vec![0.1 - 0.3 * t * t, 0.1],
                    vec![-t, 2.0 * t * (0.8 - t)],
                )
            })
            .collect();
        let res = RunResult {
            initial: rows[0].clone(),
            rows: rows[1..].to_vec(),
            profiles: Vec::new(),
            end: EndReason::EndTime,
            unchecked_instability: None,
        };
        let l = interface_loads(&res, &[0.0, 0.3], &[1.0, 1.4], p_inf);
        assert_eq!(l.len(), 2);
        assert_eq!(l[0].s, 0.0);
        assert!((l[1].s - 0.5).abs() < 1e-15, "{}", l[1].s);
        assert_eq!((l[1].r, l[1].z), (0.3, 1.4));
        let exact = 1.0 / 15.0 - 1.0 / 150.0;
        assert!((l[0].impulse - exact).abs() < 1e-15, "{}", l[0].impulse);
        assert!((l[0].p_peak - (p_inf + 0.16)).abs() < 1e-15);
        assert_eq!(l[0].t_p_peak, 0.4);
        assert!((l[0].p_min - (p_inf - 0.2)).abs() < 1e-15 && l[0].t_p_min == 1.0);
        assert!((l[0].un_peak + 0.3).abs() < 1e-15 && l[0].t_un_peak == 1.0);
        assert_eq!((l[0].vn_peak, l[0].t_vn_peak), (-1.0, 1.0));
        assert!((l[1].impulse + 0.5).abs() < 1e-15, "{}", l[1].impulse);
        assert_eq!((l[1].un_peak, l[1].t_un_peak), (0.0, 0.0));
        // the largest magnitude, signed: -0.4 at t = 1 beats +0.32 at t = 0.4
        assert!((l[1].vn_peak + 0.4).abs() < 1e-15 && l[1].t_vn_peak == 1.0);
        // without interface samples: no loads
        let none = RunResult {
            initial: Row::default(),
            rows: vec![Row::default()],
            profiles: Vec::new(),
            end: EndReason::EndTime,
            unchecked_instability: None,
        };
        assert!(interface_loads(&none, &[0.0], &[0.0], 1.0).is_empty());
    }

    #[test]
    fn csv_has_a_row_per_node() {
        let dir = std::env::temp_dir().join(format!("loads_csv_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let l = NodeLoad {
            s: 0.0,
            r: 0.0,
            z: 0.0,
            p_peak: 3.0,
            t_p_peak: 1.5,
            p_min: 0.5,
            t_p_min: 0.2,
            impulse: 0.25,
            un_peak: -1e-3,
            t_un_peak: 1.9,
            vn_peak: 0.1,
            t_vn_peak: 1.8,
        };
        let path = dir.join("interface_loads.csv");
        write_csv(&path, &[l, NodeLoad { s: 0.1, ..l }]).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        assert!(lines[0].starts_with("node,s,r,z,p_peak,t_p_peak"));
        let cells: Vec<f64> = lines[2].split(',').map(|c| c.parse().unwrap()).collect();
        assert_eq!(cells[0], 2.0);
        assert_eq!(cells[1], 0.1);
        assert_eq!(cells[8], 0.25);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
