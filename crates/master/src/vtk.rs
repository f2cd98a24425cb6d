//! ParaView / VTK output (`output.vtk = true`, `bubble-cosim run --vtk`): at every profile time
//! (and the first and last state) the bubble and the wetted boundary as surfaces of revolution
//! (XML PolyData, `.vtp`) and the structure's finite-element mesh (XML UnstructuredGrid,
//! `.vtu`: the axisymmetric section in the x-z plane, and with `output.vtk_revolve` the body
//! revolved into hexahedra), each series indexed by a `.pvd` collection so that ParaView opens
//! the whole run as a time series. The files are written by the `vtkio` crate; the `.pvd`
//! index (a list of file names and times) is written here.
//!
//! Files in `DIR/vtk/`: `bubble_NNNN.vtp` (point data `potential`, `normal_velocity` (positive
//! out of the bubble), `pressure` (the gas pressure), `speed`), `wetted_NNNN.vtp` (compliant
//! boundaries: `potential`, `normal_velocity` (the structure's, positive into the fluid, as the
//! fluid used it), `pressure`, `speed`), `structure_NNNN.vtu` (FE structures: point data
//! `displacement` (u_r, 0, u_z, preload included), `normal_velocity` and `pressure` on the
//! wetted nodes (NaN elsewhere); cell data `von_mises`), `structure_revolved_NNNN.vtu`, and
//! `bubble.pvd`, `wetted.pvd`, `structure.pvd`, `structure_revolved.pvd`. Every field comes
//! from the participants' FMU outputs (the FMU and the in-process path write the same files);
//! the structure's mesh is the one its FMU builds from the same scene (the plan's structure
//! configuration: [`crate::plan::Plan::fe_mesh`]).

use crate::participant::{real_vrs, ParticipantError};
use crate::system::{names, System};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataSet, PolyDataPiece,
    UnstructuredGridPiece, Version, VertexNumbers, Vtk,
};

/// A meridian polyline `(r, z)` revolved about the z axis into `segments` azimuthal segments: a
/// node on the axis (`r == 0`) is one point, any other a ring of `segments` points; consecutive
/// nodes are joined by quadrilaterals (triangles at the axis).
#[derive(Debug, Clone, PartialEq)]
pub struct Revolved {
    /// Point coordinates x, y, z.
    pub points: Vec<f64>,
    /// For each point, the meridian node it comes from.
    pub node_of_point: Vec<usize>,
    pub connectivity: Vec<u64>,
    pub offsets: Vec<u64>,
}

/// Revolve the meridian `(r, z)`.
pub fn revolve(r: &[f64], z: &[f64], segments: usize) -> Revolved {
    let mut out = Revolved {
        points: Vec::new(),
        node_of_point: Vec::new(),
        connectivity: Vec::new(),
        offsets: Vec::new(),
    };
    // first point of each node's ring, and whether the node is on the axis
    let mut first = Vec::with_capacity(r.len());
    for (j, (&rj, &zj)) in r.iter().zip(z).enumerate() {
        first.push(out.node_of_point.len() as u64);
        let ring = if rj == 0.0 { 1 } else { segments };
        for k in 0..ring {
            let th = 2.0 * std::f64::consts::PI * k as f64 / segments as f64;
            out.points.extend([rj * th.cos(), rj * th.sin(), zj]);
            out.node_of_point.push(j);
        }
    }
    let at = |j: usize, k: usize| {
        if r[j] == 0.0 {
            first[j]
        } else {
            first[j] + (k % segments) as u64
        }
    };
    for j in 0..r.len().saturating_sub(1) {
        if r[j] == 0.0 && r[j + 1] == 0.0 {
            continue;
        }
        for k in 0..segments {
            let mut cell = vec![at(j, k), at(j, k + 1), at(j + 1, k + 1), at(j + 1, k)];
            cell.dedup();
            if cell.first() == cell.last() && cell.len() > 1 {
                cell.pop();
            }
            out.connectivity.extend(&cell);
            out.offsets.push(out.connectivity.len() as u64);
        }
    }
    out
}

/// Point data of a revolved surface: the nodal values repeated over each node's ring.
fn ring_data(rev: &Revolved, name: &str, nodal: &[f64]) -> Attribute {
    let v: Vec<f64> = rev.node_of_point.iter().map(|&j| nodal[j]).collect();
    Attribute::scalars(name, 1).with_data(v)
}

fn export(vtk: Vtk, path: &Path) -> std::io::Result<()> {
    vtk.export(path)
        .map_err(|e| std::io::Error::other(format!("writing {}: {e:?}", path.display())))
}

fn vtk_of(title: String, data: DataSet) -> Vtk {
    Vtk {
        version: Version::new((1, 0)),
        title,
        byte_order: ByteOrder::LittleEndian,
        data,
        file_path: None,
    }
}

/// Write one surface of revolution with its nodal fields as a `.vtp`.
pub fn write_surface(
    path: &Path,
    title: &str,
    r: &[f64],
    z: &[f64],
    segments: usize,
    fields: &[(&str, &[f64])],
) -> std::io::Result<()> {
    let rev = revolve(r, z, segments);
    let point = fields
        .iter()
        .map(|(name, v)| ring_data(&rev, name, v))
        .collect();
    let piece = PolyDataPiece {
        points: rev.points.clone().into(),
        verts: None,
        lines: None,
        polys: Some(VertexNumbers::XML {
            connectivity: rev.connectivity.clone(),
            offsets: rev.offsets.clone(),
        }),
        strips: None,
        data: Attributes {
            point,
            cell: Vec::new(),
        },
    };
    export(vtk_of(title.into(), DataSet::inline(piece)), path)
}

/// The structure's fields at one time, on its mesh.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StructureFields {
    pub u_r: Vec<f64>,
    pub u_z: Vec<f64>,
    /// Per mesh node: the normal velocity and the pressure on wetted nodes, NaN elsewhere.
    pub vn: Vec<f64>,
    pub p: Vec<f64>,
    pub von_mises: Vec<f64>,
}

/// Write the axisymmetric section of `mesh` (points `(r, 0, z)`, quadrilaterals) with `f`.
pub fn write_section(
    path: &Path,
    title: &str,
    mesh: &structure::Mesh,
    f: &StructureFields,
) -> std::io::Result<()> {
    let points: Vec<f64> = mesh
        .r
        .iter()
        .zip(&mesh.z)
        .flat_map(|(&r, &z)| [r, 0.0, z])
        .collect();
    let connectivity: Vec<u64> = mesh.elements.iter().flatten().map(|&v| v as u64).collect();
    let offsets = (1..=mesh.elements.len()).map(|e| 4 * e as u64).collect();
    let piece = UnstructuredGridPiece {
        points: points.into(),
        cells: Cells {
            cell_verts: VertexNumbers::XML {
                connectivity,
                offsets,
            },
            types: vec![CellType::Quad; mesh.elements.len()],
        },
        data: structure_attributes(f, 1),
    };
    export(vtk_of(title.into(), DataSet::inline(piece)), path)
}

fn structure_attributes(f: &StructureFields, copies: usize) -> Attributes {
    let rep = |v: &[f64]| -> Vec<f64> { (0..copies).flat_map(|_| v.iter().copied()).collect() };
    Attributes {
        point: vec![
            Attribute::vectors("displacement").with_data(
                (0..copies)
                    .flat_map(|_| f.u_r.iter().zip(&f.u_z).flat_map(|(&a, &b)| [a, 0.0, b]))
                    .collect::<Vec<f64>>(),
            ),
            Attribute::scalars("normal_velocity", 1).with_data(rep(&f.vn)),
            Attribute::scalars("pressure", 1).with_data(rep(&f.p)),
        ],
        cell: vec![Attribute::scalars("von_mises", 1).with_data(rep(&f.von_mises))],
    }
}

/// Write `mesh` revolved into `segments` hexahedra per element (every node a ring of
/// `segments` points, axis nodes included, so an element on the axis gives degenerate
/// hexahedra of zero volume on their axis face), with `f` repeated over the rings. The
/// displacement stays in the (u_r, 0, u_z) components of each ring's own meridian plane
/// rotated about z.
pub fn write_revolved(
    path: &Path,
    title: &str,
    mesh: &structure::Mesh,
    f: &StructureFields,
    segments: usize,
) -> std::io::Result<()> {
    let n = mesh.n_nodes();
    let mut points = Vec::with_capacity(3 * n * segments);
    let mut disp = Vec::with_capacity(3 * n * segments);
    for k in 0..segments {
        let th = 2.0 * std::f64::consts::PI * k as f64 / segments as f64;
        let (c, s) = (th.cos(), th.sin());
        for v in 0..n {
            points.extend([mesh.r[v] * c, mesh.r[v] * s, mesh.z[v]]);
            disp.extend([f.u_r[v] * c, f.u_r[v] * s, f.u_z[v]]);
        }
    }
    let id = |k: usize, v: usize| ((k % segments) * n + v) as u64;
    let mut connectivity = Vec::new();
    for k in 0..segments {
        for el in &mesh.elements {
            connectivity.extend(el.iter().map(|&v| id(k, v)));
            connectivity.extend(el.iter().map(|&v| id(k + 1, v)));
        }
    }
    let cells = segments * mesh.elements.len();
    let rep = |v: &[f64]| -> Vec<f64> { (0..segments).flat_map(|_| v.iter().copied()).collect() };
    let piece = UnstructuredGridPiece {
        points: points.into(),
        cells: Cells {
            cell_verts: VertexNumbers::XML {
                connectivity,
                offsets: (1..=cells).map(|e| 8 * e as u64).collect(),
            },
            types: vec![CellType::Hexahedron; cells],
        },
        data: Attributes {
            point: vec![
                Attribute::vectors("displacement").with_data(disp),
                Attribute::scalars("normal_velocity", 1).with_data(rep(&f.vn)),
                Attribute::scalars("pressure", 1).with_data(rep(&f.p)),
            ],
            cell: vec![Attribute::scalars("von_mises", 1).with_data(rep(&f.von_mises))],
        },
    };
    export(vtk_of(title.into(), DataSet::inline(piece)), path)
}

/// A `.pvd` collection: the files of one series with their times.
pub fn write_pvd(path: &Path, entries: &[(f64, String)]) -> std::io::Result<()> {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n",
    );
    for (t, file) in entries {
        let _ = writeln!(
            s,
            "    <DataSet timestep=\"{t:.12e}\" group=\"\" part=\"0\" file=\"{file}\"/>"
        );
    }
    s.push_str("  </Collection>\n</VTKFile>\n");
    crate::output::write_atomic(path, s.as_bytes())
}

/// Value references of the fields the VTK files need, found once.
struct Refs {
    phi_b: Vec<u32>,
    vn_b: Vec<u32>,
    speed_b: Vec<u32>,
    phi_if: Vec<u32>,
    speed_if: Vec<u32>,
    u_r: Vec<u32>,
    u_z: Vec<u32>,
    von_mises: Vec<u32>,
}

/// The VTK time series of a run: written frame by frame, the collections at the end.
pub struct VtkSeries {
    dir: PathBuf,
    case: String,
    segments: usize,
    revolve: bool,
    mesh: Option<structure::Mesh>,
    interface: (Vec<f64>, Vec<f64>),
    refs: Refs,
    series: [(&'static str, Vec<(f64, String)>); 4],
}

impl VtkSeries {
    /// Prepare `dir` (created) for the series of the initialised system `sys` of `plan` (the
    /// structure drawn on the mesh of the plan's structure configuration).
    pub fn new(dir: &Path, plan: &crate::plan::Plan, sys: &mut System) -> anyhow::Result<Self> {
        std::fs::create_dir_all(dir)?;
        let scene = &plan.scene;
        let mesh = plan.fe_mesh().cloned();
        let nb = sys.fluid_rb_vr.len();
        let nif = sys.n_fluid_if;
        let f = sys.fluid.as_ref();
        let fl = |base: &str, n: usize| real_vrs(f, &names::indexed(base, n));
        let (mut u_r, mut u_z, mut von_mises) = (Vec::new(), Vec::new(), Vec::new());
        if let (Some(m), Some(s)) = (&mesh, sys.structure.as_ref()) {
            let p = s.participant.as_ref();
            u_r = real_vrs(p, &names::indexed("u_r", m.n_nodes()))?;
            u_z = real_vrs(p, &names::indexed("u_z", m.n_nodes()))?;
            von_mises = real_vrs(p, &names::indexed("von_mises", m.elements.len()))?;
        }
        let refs = Refs {
            phi_b: fl("phi_b", nb)?,
            vn_b: fl("vn_b", nb)?,
            speed_b: fl("speed_b", nb)?,
            phi_if: fl("phi_if", nif)?,
            speed_if: fl("speed_if", nif)?,
            u_r,
            u_z,
            von_mises,
        };
        let interface = crate::loads::fluid_interface_nodes(sys)?;
        Ok(VtkSeries {
            dir: dir.to_path_buf(),
            case: scene.case.name.clone(),
            segments: scene.output.vtk_segments as usize,
            revolve: scene.output.vtk_revolve,
            mesh,
            interface,
            refs,
            series: [
                ("bubble", Vec::new()),
                ("wetted", Vec::new()),
                ("structure", Vec::new()),
                ("structure_revolved", Vec::new()),
            ],
        })
    }

    fn get(
        p: &mut dyn crate::participant::Participant,
        vr: &[u32],
    ) -> Result<Vec<f64>, ParticipantError> {
        let mut v = vec![0.0; vr.len()];
        p.get_real(vr, &mut v)?;
        Ok(v)
    }

    fn add(&mut self, k: usize, t: f64, ext: &str) -> PathBuf {
        let (name, list) = &mut self.series[k];
        let file = format!("{name}_{:04}.{ext}", list.len());
        list.push((t, file.clone()));
        self.dir.join(file)
    }

    /// Write the frame of time `t` from the participants' current outputs (nothing when the
    /// last frame was of the same time).
    pub fn frame(&mut self, sys: &mut System, t: f64) -> anyhow::Result<()> {
        if self.series[0].1.last().is_some_and(|f| f.0 == t) {
            return Ok(());
        }
        let fl = sys.fluid.as_mut();
        let r = Self::get(fl, &sys.fluid_rb_vr)?;
        let z = Self::get(fl, &sys.fluid_zb_vr)?;
        let phi = Self::get(fl, &self.refs.phi_b)?;
        let vn = Self::get(fl, &self.refs.vn_b)?;
        let speed = Self::get(fl, &self.refs.speed_b)?;
        let mut pg = [0.0];
        let pg_vr = sys.fluid_diag_vr[fluid::fmu::FluidOutput::PGas.index()];
        fl.get_real(&[pg_vr], &mut pg)?;
        let p = vec![pg[0]; r.len()];
        let title = format!("{} t = {t}", self.case);
        let path = self.add(0, t, "vtp");
        write_surface(
            &path,
            &format!("{title}: bubble"),
            &r,
            &z,
            self.segments,
            &[
                ("potential", &phi),
                ("normal_velocity", &vn),
                ("pressure", &p),
                ("speed", &speed),
            ],
        )?;
        if sys.n_fluid_if > 0 {
            let phi = Self::get(fl, &self.refs.phi_if)?;
            let speed = Self::get(fl, &self.refs.speed_if)?;
            let p = Self::get(fl, &sys.fluid_p_vr)?;
            let vn = Self::get(fl, &sys.fluid_vn_vr)?;
            let path = self.add(1, t, "vtp");
            let (ri, zi) = self.interface.clone();
            write_surface(
                &path,
                &format!("{title}: wetted boundary"),
                &ri,
                &zi,
                self.segments,
                &[
                    ("potential", &phi),
                    ("normal_velocity", &vn),
                    ("pressure", &p),
                    ("speed", &speed),
                ],
            )?;
        }
        if let (Some(mesh), Some(s)) = (self.mesh.clone(), sys.structure.as_mut()) {
            let sp = s.participant.as_mut();
            let n = mesh.n_nodes();
            let mut f = StructureFields {
                u_r: Self::get(sp, &self.refs.u_r)?,
                u_z: Self::get(sp, &self.refs.u_z)?,
                vn: vec![f64::NAN; n],
                p: vec![f64::NAN; n],
                von_mises: Self::get(sp, &self.refs.von_mises)?,
            };
            let vn = Self::get(sp, &s.vn_vr)?;
            let p = Self::get(sp, &s.p_vr)?;
            for (i, &v) in mesh.wetted.iter().enumerate() {
                (f.vn[v], f.p[v]) = (vn[i], p[i]);
            }
            let path = self.add(2, t, "vtu");
            write_section(&path, &format!("{title}: structure section"), &mesh, &f)?;
            if self.revolve {
                let path = self.add(3, t, "vtu");
                write_revolved(
                    &path,
                    &format!("{title}: structure"),
                    &mesh,
                    &f,
                    self.segments,
                )?;
            }
        }
        Ok(())
    }

    /// Write the `.pvd` collections of the series that have frames; returns their paths.
    pub fn finish(&self) -> std::io::Result<Vec<PathBuf>> {
        let mut out = Vec::new();
        for (name, list) in &self.series {
            if !list.is_empty() {
                let p = self.dir.join(format!("{name}.pvd"));
                write_pvd(&p, list)?;
                out.push(p);
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn revolving_a_meridian() {
        // a closed meridian: pole, two rings, pole
        let r = [0.0, 1.0, 1.0, 0.0];
        let z = [1.0, 0.5, -0.5, -1.0];
        let rev = revolve(&r, &z, 8);
        assert_eq!(rev.node_of_point.len(), 1 + 8 + 8 + 1);
        assert_eq!(rev.points.len(), 3 * 18);
        // 8 triangles, 8 quadrilaterals, 8 triangles
        assert_eq!(rev.offsets.len(), 24);
        let sizes: Vec<u64> = std::iter::once(rev.offsets[0])
            .chain(rev.offsets.windows(2).map(|w| w[1] - w[0]))
            .collect();
        assert!(sizes[..8].iter().all(|&s| s == 3));
        assert!(sizes[8..16].iter().all(|&s| s == 4));
        assert!(sizes[16..].iter().all(|&s| s == 3));
        assert_eq!(
            *rev.offsets.last().unwrap() as usize,
            rev.connectivity.len()
        );
        assert!(rev.connectivity.iter().all(|&i| (i as usize) < 18));
        // ring points are on the circle of their node
        for (p, &j) in rev.points.chunks(3).zip(&rev.node_of_point) {
            assert!((p[0].hypot(p[1]) - r[j]).abs() < 1e-15 && p[2] == z[j]);
        }
        // an open line from the axis (a patch): one point, then rings
        let rev = revolve(&[0.0, 0.5, 1.0], &[0.0; 3], 4);
        assert_eq!((rev.node_of_point.len(), rev.offsets.len()), (9, 8));
    }

    #[test]
    fn pvd_lists_the_files_with_their_times() {
        let dir = std::env::temp_dir().join(format!("vtk_pvd_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("bubble.pvd");
        write_pvd(
            &p,
            &[(0.0, "a_0000.vtp".into()), (0.5, "a_0001.vtp".into())],
        )
        .unwrap();
        let s = std::fs::read_to_string(&p).unwrap();
        assert!(s.contains("type=\"Collection\""));
        assert!(
            s.contains("timestep=\"5.000000000000e-1\" group=\"\" part=\"0\" file=\"a_0001.vtp\"")
        );
        assert_eq!(s.matches("<DataSet").count(), 2);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
