//! The animation of a run (`output.animation = true`, `bubble-cosim animate OUTDIR`): the
//! bubble profile and the deformed structure outline over time as `animation.gif`, the time on
//! every frame and the structure's displacement (beyond the preload, along the outline's normal)
//! scaled by a printed factor so that its largest value is 4 % of the window.
//!
//! A run records the bubble nodes and the structure's normal displacement `un` on its wetted
//! nodes after every step (FMU outputs `r_b`, `z_b`, `un`) and keeps at most [`MAX_FRAMES`],
//! evenly spaced half in time, half in step number (the steps shorten as the bubble collapses,
//! so the fast end of the collapse gets more frames than an even spacing in time would give);
//! they are written to `frames.csv`, from which `bubble-cosim animate` draws the GIF again.

use crate::participant::ParticipantError;
use crate::system::System;
use plotters::prelude::*;
use std::io::Write;
use std::path::Path;

/// The most frames an animation keeps.
pub const MAX_FRAMES: usize = 120;
/// Delay between frames (ms): 120 frames play in about 10 s.
pub const FRAME_DELAY_MS: u32 = 80;

/// One frame: the bubble's nodes and the structure's normal displacement beyond the preload on
/// its undisturbed wetted outline.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub t: f64,
    pub r: Vec<f64>,
    pub z: Vec<f64>,
    /// Undisturbed wetted outline (empty without a structure) and `un - un(0)` on it.
    pub outline_r: Vec<f64>,
    pub outline_z: Vec<f64>,
    pub un: Vec<f64>,
}

/// Records a frame after every step.
pub struct Recorder {
    rb: Vec<u32>,
    zb: Vec<u32>,
    un: Option<Vec<u32>>,
    outline: (Vec<f64>, Vec<f64>),
    un0: Option<Vec<f64>>,
    frames: Vec<Frame>,
}

impl Recorder {
    /// A recorder for the initialised system `sys`.
    pub fn new(sys: &System) -> Recorder {
        let (un, outline) = match &sys.structure {
            Some(s) => (Some(s.un_vr.clone()), sys.interface_outline.clone()),
            None => (None, (Vec::new(), Vec::new())),
        };
        Recorder {
            rb: sys.fluid_rb_vr.clone(),
            zb: sys.fluid_zb_vr.clone(),
            un,
            outline,
            un0: None,
            frames: Vec::new(),
        }
    }

    /// Record the state of time `t`.
    pub fn record(&mut self, sys: &mut System, t: f64) -> Result<(), ParticipantError> {
        let mut r = vec![0.0; self.rb.len()];
        let mut z = vec![0.0; self.zb.len()];
        sys.fluid.get_real(&self.rb, &mut r)?;
        sys.fluid.get_real(&self.zb, &mut z)?;
        let mut un = Vec::new();
        if let (Some(vr), Some(s)) = (&self.un, sys.structure.as_mut()) {
            un = vec![0.0; vr.len()];
            s.participant.get_real(vr, &mut un)?;
            let u0 = self.un0.get_or_insert_with(|| un.clone());
            un.iter_mut().zip(u0.iter()).for_each(|(u, a)| *u -= a);
        }
        self.frames.push(Frame {
            t,
            r,
            z,
            outline_r: self.outline.0.clone(),
            outline_z: self.outline.1.clone(),
            un,
        });
        Ok(())
    }

    /// The frames kept: at most [`MAX_FRAMES`] ([`thin`]), the first and the last included.
    pub fn finish(self) -> Vec<Frame> {
        thin(self.frames, MAX_FRAMES)
    }
}

/// At most `max` of `frames`, first and last kept (consecutive frames of the same time, such
/// as the final state recorded twice, once), evenly spaced in `u = (t / t_last + k / (n - 1)) / 2`,
/// half time and half step number: the growth keeps its frames and the fast end of the collapse,
/// where the steps are short, gets more than an even spacing in time would give.
pub fn thin(mut frames: Vec<Frame>, max: usize) -> Vec<Frame> {
    frames.dedup_by(|b, a| a.t == b.t);
    let n = frames.len();
    if n <= max || max < 2 {
        return frames;
    }
    let (t0, t1) = (frames[0].t, frames[n - 1].t);
    let u: Vec<f64> = frames
        .iter()
        .enumerate()
        .map(|(k, f)| 0.5 * ((f.t - t0) / (t1 - t0) + k as f64 / (n - 1) as f64))
        .collect();
    let mut keep: Vec<usize> = (0..max)
        .map(|j| {
            let target = j as f64 / (max - 1) as f64;
            u.partition_point(|&x| x < target - 1e-12).min(n - 1)
        })
        .collect();
    keep.dedup();
    frames
        .into_iter()
        .enumerate()
        .filter(|(i, _)| keep.binary_search(i).is_ok())
        .map(|(_, f)| f)
        .collect()
}

/// Write `frames.csv`: `frame,t,part,node,r,z,un` (part `bubble` with un = 0, or `structure`:
/// the undisturbed wetted node and its normal displacement beyond the preload).
pub fn write_frames(path: &Path, frames: &[Frame]) -> std::io::Result<()> {
    let mut f = Vec::new();
    writeln!(f, "frame,t,part,node,r,z,un")?;
    for (k, fr) in frames.iter().enumerate() {
        for (i, (r, z)) in fr.r.iter().zip(&fr.z).enumerate() {
            writeln!(f, "{k},{:.12e},bubble,{},{r:.12e},{z:.12e},0", fr.t, i + 1)?;
        }
        for (i, ((r, z), u)) in fr
            .outline_r
            .iter()
            .zip(&fr.outline_z)
            .zip(&fr.un)
            .enumerate()
        {
            writeln!(
                f,
                "{k},{:.12e},structure,{},{r:.12e},{z:.12e},{u:.12e}",
                fr.t,
                i + 1
            )?;
        }
    }
    crate::output::write_atomic(path, &f)
}

/// Largest frames.csv read: [`MAX_FRAMES`] frames of at most 2001 bubble and 10001 structure
/// nodes at about 80 bytes a row are 115 MB; a longer file (or a device such as /dev/zero) is
/// not one a run wrote.
pub const MAX_FRAMES_BYTES: u64 = 256 << 20;

/// Read `frames.csv` back. Every value must be finite (the window is fitted to them).
pub fn read_frames(path: &Path) -> Result<Vec<Frame>, String> {
    use std::io::Read;
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FRAMES_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| format!("reading {}: {e}", path.display()))?;
    if bytes.len() as u64 > MAX_FRAMES_BYTES {
        return Err(format!(
            "{}: longer than {} MiB, not a frames.csv a run wrote",
            path.display(),
            MAX_FRAMES_BYTES >> 20
        ));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "{}: invalid UTF-8 at byte offset {}: not a frames.csv",
            path.display(),
            e.utf8_error().valid_up_to()
        )
    })?;
    let mut frames: Vec<Frame> = Vec::new();
    for (ln, line) in text.lines().enumerate().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        let bad = || {
            format!(
                "{}:{}: not a frames.csv row: {line}",
                path.display(),
                ln + 1
            )
        };
        if c.len() != 7 {
            return Err(bad());
        }
        let k: usize = c[0].parse().map_err(|_| bad())?;
        let num = |s: &str| match s.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(format!(
                "{}:{}: {s} in {line}: every value of frames.csv must be finite",
                path.display(),
                ln + 1
            )),
            Err(_) => Err(bad()),
        };
        let (t, r, z, u) = (num(c[1])?, num(c[4])?, num(c[5])?, num(c[6])?);
        if k == frames.len() {
            frames.push(Frame {
                t,
                r: Vec::new(),
                z: Vec::new(),
                outline_r: Vec::new(),
                outline_z: Vec::new(),
                un: Vec::new(),
            });
        } else if k + 1 != frames.len() {
            return Err(bad());
        }
        let f = frames.last_mut().expect("pushed");
        match c[2] {
            "bubble" => {
                f.r.push(r);
                f.z.push(z);
            }
            "structure" => {
                f.outline_r.push(r);
                f.outline_z.push(z);
                f.un.push(u);
            }
            _ => return Err(bad()),
        }
    }
    if frames.is_empty() {
        return Err(format!("{}: no frames", path.display()));
    }
    Ok(frames)
}

/// Unit normals of a wetted outline, pointing into the fluid: the tangent (in node order: from
/// the axis outward, or north to south pole) turned by +90 degrees.
pub fn outline_normals(r: &[f64], z: &[f64]) -> Vec<[f64; 2]> {
    let n = r.len();
    (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            let (tr, tz) = (r[b] - r[a], z[b] - z[a]);
            let l = tr.hypot(tz);
            if l > 0.0 {
                [-tz / l, tr / l]
            } else {
                [0.0, 1.0]
            }
        })
        .collect()
}

/// Draw `animation.gif`; returns the displacement scale used.
pub fn render(path: &Path, case: &str, frames: &[Frame]) -> Result<f64, String> {
    let first = frames.first().ok_or("no frames")?;
    // a non-finite coordinate would make the window (and the axis ticks) infinite
    if let Some((k, f)) = frames.iter().enumerate().find(|(_, f)| {
        ![&f.r, &f.z, &f.outline_r, &f.outline_z, &f.un]
            .iter()
            .all(|v| v.iter().all(|x| x.is_finite()))
            || !f.t.is_finite()
    }) {
        return Err(format!(
            "frame {k} (t = {}) holds a non-finite value: nothing drawn",
            f.t
        ));
    }
    // a fixed square window around every bubble and the top of the structure
    let rmax = frames
        .iter()
        .flat_map(|f| f.r.iter().copied())
        .fold(0.1f64, f64::max);
    let (mut z0, mut z1) = (f64::MAX, f64::MIN);
    for z in frames.iter().flat_map(|f| f.z.iter()) {
        z0 = z0.min(*z);
        z1 = z1.max(*z);
    }
    if let Some(top) = first.outline_z.iter().copied().reduce(f64::max) {
        z0 = z0.min(top - 0.15 * (z1 - z0));
    }
    let half = (1.25 * rmax).max(0.55 * (z1 - z0));
    let zc = 0.5 * (z0 + z1);
    let umax = frames
        .iter()
        .flat_map(|f| f.un.iter().map(|u| u.abs()))
        .fold(0.0f64, f64::max);
    let scale = if umax > 0.0 {
        0.04 * 2.25 * half / umax
    } else {
        1.0
    };
    let normals = outline_normals(&first.outline_r, &first.outline_z);
    // the outline as far as it stays in the window (a sphere leaves it downward)
    let bottom = zc - half;
    let shown = first
        .outline_z
        .iter()
        .position(|&z| z < bottom)
        .map_or(first.outline_z.len(), |k| k + 1);
    crate::plot::register_fonts();
    let root = BitMapBackend::gif(path, (560, 560), FRAME_DELAY_MS)
        .map_err(|e| e.to_string())?
        .into_drawing_area();
    for f in frames {
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .caption(format!("{case}   t = {:.4}", f.t), ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(45)
            // equal scales, with room above the bubble for the legend
            .build_cartesian_2d(-1.125 * half..1.125 * half, zc - half..zc + 1.25 * half)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("r")
            .y_desc("z")
            .draw()
            .map_err(|e| e.to_string())?;
        let mirror = |r: &[f64], z: &[f64]| -> Vec<(f64, f64)> {
            r.iter()
                .zip(z)
                .rev()
                .map(|(r, z)| (-r, *z))
                .chain(r.iter().zip(z).map(|(r, z)| (*r, *z)))
                .collect()
        };
        if !f.outline_r.is_empty() {
            let grey = RGBColor(170, 170, 170);
            let (or, oz) = (&f.outline_r[..shown], &f.outline_z[..shown]);
            chart
                .draw_series(LineSeries::new(mirror(or, oz), grey.stroke_width(2)))
                .map_err(|e| e.to_string())?
                .label("structure at rest")
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey));
            let (dr, dz): (Vec<f64>, Vec<f64>) = or
                .iter()
                .zip(oz)
                .zip(f.un.iter().zip(&normals))
                .map(|((r, z), (u, n))| (r + scale * u * n[0], z + scale * u * n[1]))
                .unzip();
            chart
                .draw_series(LineSeries::new(mirror(&dr, &dz), BLACK.stroke_width(3)))
                .map_err(|e| e.to_string())?
                .label(format!("structure, displacement x {scale:.3e}"))
                .legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(3))
                });
        }
        let bubble: Vec<(f64, f64)> =
            f.r.iter()
                .zip(&f.z)
                .map(|(r, z)| (*r, *z))
                .chain(f.r.iter().zip(&f.z).rev().map(|(r, z)| (-r, *z)))
                .collect();
        chart
            .draw_series(LineSeries::new(bubble, BLUE.stroke_width(2)))
            .map_err(|e| e.to_string())?
            .label("bubble")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(scale)
}

/// `bubble-cosim animate OUTDIR`: animation.gif from OUTDIR/frames.csv.
pub fn animate_dir(dir: &Path) -> Result<(usize, f64), String> {
    let frames_path = dir.join("frames.csv");
    if !frames_path.exists() {
        return Err(format!(
            "{} not found: a run writes it with output.animation = true (--set output.animation=true)",
            frames_path.display()
        ));
    }
    let frames = read_frames(&frames_path)?;
    let case = std::fs::read_to_string(dir.join("summary.json"))
        .ok()
        .and_then(|s| serde_json::from_str::<serde_json::Value>(&s).ok())
        .and_then(|v| v.get("case").and_then(|c| c.as_str()).map(String::from))
        .unwrap_or_default();
    // drawn beside and renamed: an existing animation.gif is replaced only by a complete one
    let gif = dir.join("animation.gif");
    let partial = dir.join(".animation.gif.partial");
    let scale = render(&partial, &case, &frames)
        .map_err(|e| format!("drawing {}: {e}", partial.display()))
        .and_then(|scale| {
            std::fs::rename(&partial, &gif)
                .map(|()| scale)
                .map_err(|e| format!("renaming {} to {}: {e}", partial.display(), gif.display()))
        })
        .inspect_err(|_| {
            let _ = std::fs::remove_file(&partial);
        })?;
    Ok((frames.len(), scale))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(t: f64) -> Frame {
        Frame {
            t,
            r: vec![0.0, 0.5, 0.0],
            z: vec![2.0, 1.5, 1.0],
            outline_r: vec![0.0, 1.0],
            outline_z: vec![0.0, 0.0],
            un: vec![1e-3 * t, 0.0],
        }
    }

    #[test]
    fn thinning_keeps_the_ends_and_spaces_evenly() {
        let frames: Vec<Frame> = (0..=100).map(|k| frame(k as f64)).collect();
        let kept = thin(frames.clone(), 11);
        let ts: Vec<f64> = kept.iter().map(|f| f.t).collect();
        assert_eq!(ts, (0..=10).map(|k| 10.0 * k as f64).collect::<Vec<_>>());
        assert_eq!(thin(frames[..5].to_vec(), 11).len(), 5);
        // steps that shorten: t = 1 - (1 - k/100)^3 crowds the end; the middle frame (u = 1/2)
        // is at k = 32, t = 0.686: between an even spacing in time (0.5) and in steps (0.875)
        let t_of = |k: usize| 1.0 - (1.0 - k as f64 / 100.0).powi(3);
        let crowded: Vec<Frame> = (0..=100).map(|k| frame(t_of(k))).collect();
        let kept = thin(crowded, 21);
        assert_eq!(kept.len(), 21);
        assert_eq!((kept[0].t, kept[20].t), (0.0, 1.0));
        assert_eq!(kept[10].t, t_of(32));
        // the final state recorded twice is one frame
        let mut twice = frames[..3].to_vec();
        twice.push(frame(2.0));
        assert_eq!(thin(twice, 11).len(), 3);
    }

    #[test]
    fn normals_point_into_the_fluid() {
        // a flat wall from the axis outward: up
        let n = outline_normals(&[0.0, 1.0, 2.0], &[0.0; 3]);
        assert!(n.iter().all(|v| v == &[0.0, 1.0]));
        // a sphere of radius 1 about (0, -1), north to south: radially outward
        let th: Vec<f64> = (0..=8)
            .map(|k| std::f64::consts::PI * k as f64 / 8.0)
            .collect();
        let r: Vec<f64> = th.iter().map(|t| t.sin()).collect();
        let z: Vec<f64> = th.iter().map(|t| t.cos() - 1.0).collect();
        for (i, v) in outline_normals(&r, &z).iter().enumerate() {
            let radial = [r[i], z[i] + 1.0];
            let dot = v[0] * radial[0] + v[1] * radial[1];
            assert!(dot > 0.97, "node {i}: {v:?}");
        }
    }

    #[test]
    fn frames_round_trip_and_render() {
        let dir = std::env::temp_dir().join(format!("animate_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let frames: Vec<Frame> = (0..4).map(|k| frame(0.25 * k as f64)).collect();
        let p = dir.join("frames.csv");
        write_frames(&p, &frames).unwrap();
        assert_eq!(read_frames(&p).unwrap(), frames);
        std::fs::write(
            dir.join("bad.csv"),
            "frame,t,part,node,r,z,un\n0,0,x,1,0,0,0\n",
        )
        .unwrap();
        assert!(read_frames(&dir.join("bad.csv"))
            .unwrap_err()
            .contains("bad.csv:2"));
        let err = animate_dir(&dir.join("nowhere")).unwrap_err();
        assert!(err.contains("output.animation = true"), "{err}");
        // the GIF: the largest displacement (7.5e-4) drawn as 4 % of the window (its height:
        // 2.25 x 0.55 times the span from 0.15 below the structure's top at z = 0 to the
        // bubble's top)
        let (n, scale) = animate_dir(&dir).unwrap();
        assert_eq!(n, 4);
        let window = 2.25 * 0.55 * 2.15;
        assert!((scale * 7.5e-4 - 0.04 * window).abs() < 1e-12, "{scale}");
        let gif = std::fs::read(dir.join("animation.gif")).unwrap();
        assert_eq!(&gif[..6], b"GIF89a");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
