//! Meshes: nodes, 4-node elements with a material group each, nodal constraints and the ordered
//! wetted (fluid-structure interface) node list; generators for the project's geometries.
//!
//! Conventions (see the crate docs): z up, axisymmetric about z; wetted nodes are ordered from the
//! axis outward (flat walls) or from the north pole to the south pole (sphere).

use crate::element;
use crate::error::{invalid, StructureError};
use crate::material::Material;
use nalgebra::Vector2;

/// A finite-element mesh in the meridian plane.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Node radii (>= 0).
    pub r: Vec<f64>,
    /// Node heights.
    pub z: Vec<f64>,
    /// Element connectivity, counter-clockwise in (r, z).
    pub elements: Vec<[usize; 4]>,
    /// Material group of each element (index into the material list).
    pub group: Vec<usize>,
    /// Radial displacement held at zero (axis nodes must have this).
    pub fix_r: Vec<bool>,
    /// Vertical displacement held at zero.
    pub fix_z: Vec<bool>,
    /// Wetted nodes in interface order; consecutive nodes must share an element edge.
    pub wetted: Vec<usize>,
    /// Optional: for each wetted node, the nodes of the line through the thickness below it
    /// (used for the interface mass per area). Generators fill it.
    pub columns: Option<Vec<Vec<usize>>>,
}

/// Condition at the outer edge r = R of a layered wall.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum EdgeCondition {
    /// No constraint.
    Free,
    /// u_z = 0 (the Duncan-Zhang membrane edge).
    #[default]
    VerticalFixed,
    /// u_r = u_z = 0.
    Fixed,
}

/// One layer of a layered wall, listed from the wetted top (z = 0) downwards.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layer {
    /// Thickness (> 0).
    pub thickness: f64,
    /// Elements through the thickness (>= 1).
    pub n_elems: usize,
    /// Material of the layer.
    pub material: Material,
}

fn signed_area(x: &[[f64; 2]; 4]) -> f64 {
    let mut s = 0.0;
    for a in 0..4 {
        let b = (a + 1) % 4;
        s += x[a][0] * x[b][1] - x[b][0] * x[a][1];
    }
    0.5 * s
}

impl Mesh {
    /// Number of nodes.
    pub fn n_nodes(&self) -> usize {
        self.r.len()
    }

    /// Coordinates of element `e`.
    pub fn element_coords(&self, e: usize) -> element::Coords {
        let c = self.elements[e];
        [0, 1, 2, 3].map(|a| Vector2::new(self.r[c[a]], self.z[c[a]]))
    }

    /// Check sizes, connectivity, element geometry, axis constraints and the wetted list.
    pub fn validate(&self, n_materials: usize) -> Result<(), StructureError> {
        let n = self.r.len();
        if self.z.len() != n || self.fix_r.len() != n || self.fix_z.len() != n {
            return Err(StructureError::InvalidMesh(format!(
                "node arrays differ in length: r {}, z {}, fix_r {}, fix_z {}",
                n,
                self.z.len(),
                self.fix_r.len(),
                self.fix_z.len()
            )));
        }
        if self.group.len() != self.elements.len() {
            return Err(StructureError::InvalidMesh(format!(
                "{} elements but {} group entries",
                self.elements.len(),
                self.group.len()
            )));
        }
        if self.elements.is_empty() {
            return Err(StructureError::InvalidMesh("no elements".into()));
        }
        let scale = self
            .r
            .iter()
            .chain(&self.z)
            .fold(0.0_f64, |m, v| m.max(v.abs()))
            .max(1e-300);
        for (e, c) in self.elements.iter().enumerate() {
            for &v in c {
                if v >= n {
                    return Err(StructureError::InvalidMesh(format!(
                        "element {e} refers to node {v} of {n}"
                    )));
                }
            }
            if self.group[e] >= n_materials {
                return Err(StructureError::InvalidMesh(format!(
                    "element {e} has material group {} but only {n_materials} materials are given",
                    self.group[e]
                )));
            }
            element::check_geometry(&self.element_coords(e), e)?;
        }
        for v in 0..n {
            if self.r[v].abs() <= 1e-12 * scale && !self.fix_r[v] {
                return Err(StructureError::InvalidMesh(format!(
                    "node {v} lies on the axis (r = {}) but its radial displacement is not fixed",
                    self.r[v]
                )));
            }
        }
        if self.wetted.len() < 2 {
            return Err(StructureError::InvalidMesh(
                "wetted surface needs at least 2 nodes".into(),
            ));
        }
        for (k, e) in self.wetted_edge_elements().iter().enumerate() {
            if e.is_none() {
                return Err(StructureError::InvalidMesh(format!(
                    "wetted nodes {} and {} (positions {k}, {}) are not an element edge",
                    self.wetted[k],
                    self.wetted[k + 1],
                    k + 1
                )));
            }
        }
        if let Some(cols) = &self.columns {
            if let Some(&v) = cols.iter().flatten().find(|&&v| v >= n) {
                return Err(StructureError::InvalidMesh(format!(
                    "columns refer to node {v} of {n}"
                )));
            }
            if cols.len() != self.wetted.len() {
                return Err(StructureError::InvalidMesh(
                    "columns must have one entry per wetted node".into(),
                ));
            }
        }
        Ok(())
    }

    /// Element that has (a, b) as one of its edges (linear search; see [`Mesh::wetted_edge_elements`]).
    pub fn edge_element(&self, a: usize, b: usize) -> Option<usize> {
        self.elements.iter().position(|c| {
            (0..4).any(|k| {
                let (p, q) = (c[k], c[(k + 1) % 4]);
                (p == a && q == b) || (p == b && q == a)
            })
        })
    }

    /// For each wetted edge k (nodes k, k+1), the element it belongs to; None if not an edge.
    pub fn wetted_edge_elements(&self) -> Vec<Option<usize>> {
        let mut map = std::collections::HashMap::with_capacity(4 * self.elements.len());
        for (e, c) in self.elements.iter().enumerate() {
            for k in 0..4 {
                let (p, q) = (c[k], c[(k + 1) % 4]);
                map.entry((p.min(q), p.max(q))).or_insert(e);
            }
        }
        self.wetted
            .windows(2)
            .map(|w| map.get(&(w[0].min(w[1]), w[0].max(w[1]))).copied())
            .collect()
    }

    /// Outward unit normals (out of the structure, into the fluid) of all wetted edges.
    pub fn edge_normals(&self) -> Vec<[f64; 2]> {
        self.wetted_edge_elements()
            .iter()
            .enumerate()
            .map(|(k, e)| self.edge_normal_in(k, e.expect("validated mesh")))
            .collect()
    }

    fn edge_normal_in(&self, k: usize, e: usize) -> [f64; 2] {
        let (a, b) = (self.wetted[k], self.wetted[k + 1]);
        let (dr, dz) = (self.r[b] - self.r[a], self.z[b] - self.z[a]);
        let len = dr.hypot(dz);
        let mut nrm = [dz / len, -dr / len];
        let c = self.elements[e];
        let cr: f64 = c.iter().map(|&v| self.r[v]).sum::<f64>() / 4.0;
        let cz: f64 = c.iter().map(|&v| self.z[v]).sum::<f64>() / 4.0;
        let mr = 0.5 * (self.r[a] + self.r[b]) - cr;
        let mz = 0.5 * (self.z[a] + self.z[b]) - cz;
        if nrm[0] * mr + nrm[1] * mz < 0.0 {
            nrm = [-nrm[0], -nrm[1]];
        }
        nrm
    }

    /// Outward unit normal at each wetted node: length-weighted mean of the adjacent edge normals;
    /// on the axis the normal is exactly +-z by symmetry.
    pub fn node_normals(&self) -> Vec<[f64; 2]> {
        let nw = self.wetted.len();
        let mut acc = vec![[0.0; 2]; nw];
        let en = self.edge_normals();
        for k in 0..nw - 1 {
            let (a, b) = (self.wetted[k], self.wetted[k + 1]);
            let len = (self.r[b] - self.r[a]).hypot(self.z[b] - self.z[a]);
            let n = en[k];
            for j in [k, k + 1] {
                acc[j][0] += len * n[0];
                acc[j][1] += len * n[1];
            }
        }
        let scale = self
            .r
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()))
            .max(1e-300);
        acc.iter()
            .enumerate()
            .map(|(j, v)| {
                if self.r[self.wetted[j]].abs() <= 1e-12 * scale {
                    [0.0, v[1].signum()]
                } else {
                    let l = v[0].hypot(v[1]);
                    [v[0] / l, v[1] / l]
                }
            })
            .collect()
    }
}

fn check_pos(name: &str, v: f64) -> Result<(), StructureError> {
    if !(v.is_finite() && v > 0.0) {
        return Err(invalid(name, v, "> 0 and finite"));
    }
    Ok(())
}

fn check_count(name: &str, v: usize) -> Result<(), StructureError> {
    if v == 0 {
        return Err(invalid(name, 0.0, ">= 1"));
    }
    Ok(())
}

/// Layered flat wall: wetted top at z = 0, layers downwards, radius `radius` with `n_radial`
/// equal elements; base fixed, axis nodes radially fixed, `edge` applied to every node at r = R.
/// Node (row k from the top, column i from the axis) has index `k * (n_radial + 1) + i`.
/// Returns the mesh and the material list (one group per layer).
pub fn layered_wall(
    radius: f64,
    n_radial: usize,
    layers: &[Layer],
    edge: EdgeCondition,
) -> Result<(Mesh, Vec<Material>), StructureError> {
    check_pos("radius", radius)?;
    check_count("n_radial", n_radial)?;
    if layers.is_empty() {
        return Err(invalid(
            "layers",
            0.0,
            "at least one layer (thickness, elements, material)",
        ));
    }
    let mut zs = vec![0.0];
    let mut row_group = Vec::new();
    for (l, layer) in layers.iter().enumerate() {
        check_pos(&format!("layers[{l}].thickness"), layer.thickness)?;
        check_count(&format!("layers[{l}].n_elems"), layer.n_elems)?;
        layer.material.validate(&format!("layers[{l}].material"))?;
        let z0 = *zs.last().unwrap();
        for k in 1..=layer.n_elems {
            zs.push(z0 - layer.thickness * k as f64 / layer.n_elems as f64);
            row_group.push(l);
        }
    }
    let nc = n_radial + 1;
    let nrow = zs.len();
    let id = |k: usize, i: usize| k * nc + i;
    let mut r = Vec::with_capacity(nrow * nc);
    let mut z = Vec::with_capacity(nrow * nc);
    let mut fix_r = Vec::with_capacity(nrow * nc);
    let mut fix_z = Vec::with_capacity(nrow * nc);
    for (k, &zk) in zs.iter().enumerate() {
        for i in 0..nc {
            r.push(radius * i as f64 / n_radial as f64);
            z.push(zk);
            let base = k == nrow - 1;
            let on_edge = i == n_radial;
            fix_r.push(base || i == 0 || (on_edge && edge == EdgeCondition::Fixed));
            fix_z.push(base || (on_edge && edge != EdgeCondition::Free));
        }
    }
    let mut elements = Vec::new();
    let mut group = Vec::new();
    for (k, &g) in row_group.iter().enumerate() {
        for i in 0..n_radial {
            elements.push([id(k + 1, i), id(k + 1, i + 1), id(k, i + 1), id(k, i)]);
            group.push(g);
        }
    }
    let wetted: Vec<usize> = (0..nc).map(|i| id(0, i)).collect();
    let columns = Some(
        (0..nc)
            .map(|i| (0..nrow).map(|k| id(k, i)).collect())
            .collect(),
    );
    let mesh = Mesh {
        r,
        z,
        elements,
        group,
        fix_r,
        fix_z,
        wetted,
        columns,
    };
    let mats: Vec<Material> = layers.iter().map(|l| l.material).collect();
    mesh.validate(mats.len())?;
    Ok((mesh, mats))
}

/// Spherical shell of outer radius `outer_radius` and wall `thickness`, centred at (0, -R_s) so that
/// its north pole is at the origin. `n_meridional` equal-angle elements pole to pole, `n_thickness`
/// through the wall. Axis nodes radially fixed and free vertically (the rigid heave mode is free).
/// Wetted nodes: the outer surface from north to south pole. Node (k from the outer surface,
/// i from the north pole) has index `k * (n_meridional + 1) + i`. One material group (0).
pub fn spherical_shell(
    outer_radius: f64,
    thickness: f64,
    n_meridional: usize,
    n_thickness: usize,
) -> Result<Mesh, StructureError> {
    check_pos("outer_radius", outer_radius)?;
    check_pos("thickness", thickness)?;
    check_count("n_meridional", n_meridional)?;
    check_count("n_thickness", n_thickness)?;
    if n_meridional < 2 {
        return Err(invalid("n_meridional", n_meridional as f64, ">= 2"));
    }
    if !(thickness < outer_radius) {
        return Err(invalid(
            "thickness",
            thickness,
            &format!("< `outer_radius` = {outer_radius}"),
        ));
    }
    let nc = n_meridional + 1;
    let id = |k: usize, i: usize| k * nc + i;
    let (mut r, mut z, mut fix_r, mut fix_z) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for k in 0..=n_thickness {
        let rho = outer_radius - thickness * k as f64 / n_thickness as f64;
        for i in 0..nc {
            let th = std::f64::consts::PI * i as f64 / n_meridional as f64;
            let (s, c) = if i == 0 {
                (0.0, 1.0)
            } else if i == n_meridional {
                (0.0, -1.0)
            } else {
                th.sin_cos()
            };
            r.push(rho * s);
            z.push(-outer_radius + rho * c);
            fix_r.push(i == 0 || i == n_meridional);
            fix_z.push(false);
        }
    }
    let mut elements = Vec::new();
    for k in 0..n_thickness {
        for i in 0..n_meridional {
            let mut c = [id(k, i), id(k, i + 1), id(k + 1, i + 1), id(k + 1, i)];
            let x = c.map(|v| [r[v], z[v]]);
            if signed_area(&x) < 0.0 {
                c = [c[0], c[3], c[2], c[1]];
            }
            elements.push(c);
        }
    }
    let group = vec![0; elements.len()];
    let wetted: Vec<usize> = (0..nc).map(|i| id(0, i)).collect();
    let columns = Some(
        (0..nc)
            .map(|i| (0..=n_thickness).map(|k| id(k, i)).collect())
            .collect(),
    );
    let mesh = Mesh {
        r,
        z,
        elements,
        group,
        fix_r,
        fix_z,
        wetted,
        columns,
    };
    mesh.validate(1)?;
    Ok(mesh)
}

/// Shell density for a dimensionless sphere mass `M* = rho_s (R_s^3 - R_i^3) / (rho_f R_max^3)`
/// (docs/PHYSICS.md, "Validation cases", scene `compliant_sphere`), `R_i = R_s - t_s`.
pub fn sphere_density_for_m_star(
    m_star: f64,
    outer_radius: f64,
    thickness: f64,
    rho_f: f64,
    r_max: f64,
) -> Result<f64, StructureError> {
    check_pos("m_star", m_star)?;
    check_pos("outer_radius", outer_radius)?;
    check_pos("thickness", thickness)?;
    check_pos("rho_f", rho_f)?;
    check_pos("r_max", r_max)?;
    if !(thickness < outer_radius) {
        return Err(invalid(
            "thickness",
            thickness,
            &format!("< `outer_radius` = {outer_radius}"),
        ));
    }
    let ri = outer_radius - thickness;
    Ok(m_star * rho_f * r_max.powi(3) / (outer_radius.powi(3) - ri.powi(3)))
}

/// Parameters of the Duncan & Zhang spring-backed membrane as a finite-element wall
/// (docs/PHYSICS.md, "Validation cases", scene `membrane_dz`; report Eqs. 22-27). Defaults are the
/// report's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DzWallParams {
    /// Membrane mass per area M* = rho_m t_m (default 2).
    pub m_star: f64,
    /// Spring constant per area K* = E_b / t_b (default 2).
    pub k_star: f64,
    /// Membrane radius (default 2.5).
    pub radius: f64,
    /// Radial elements (default 20).
    pub n_radial: usize,
    /// Membrane thickness (default 1/32), one element.
    pub t_m: f64,
    /// Backing thickness (default 0.25), two element rows.
    pub t_b: f64,
    /// E_m / (E_b t_m / t_b), the "E_m >> E_b t_m / t_b" factor (default 1000).
    pub membrane_stiffness_ratio: f64,
    /// rho_b t_b / (rho_m t_m), the "rho_b t_b << rho_m t_m" factor (default 1e-3).
    pub backing_mass_fraction: f64,
}

impl Default for DzWallParams {
    fn default() -> Self {
        Self {
            m_star: 2.0,
            k_star: 2.0,
            radius: 2.5,
            n_radial: 20,
            t_m: 1.0 / 32.0,
            t_b: 0.25,
            membrane_stiffness_ratio: 1000.0,
            backing_mass_fraction: 1e-3,
        }
    }
}

impl DzWallParams {
    /// The two layers (membrane, backing), nu = 0 as in the report.
    pub fn layers(&self) -> Result<[Layer; 2], StructureError> {
        check_pos("m_star", self.m_star)?;
        check_pos("k_star", self.k_star)?;
        check_pos("t_m", self.t_m)?;
        check_pos("t_b", self.t_b)?;
        check_pos("membrane_stiffness_ratio", self.membrane_stiffness_ratio)?;
        check_pos("backing_mass_fraction", self.backing_mass_fraction)?;
        let e_b = self.k_star * self.t_b;
        let e_m = self.membrane_stiffness_ratio * e_b * self.t_m / self.t_b;
        let rho_m = self.m_star / self.t_m;
        let rho_b = self.backing_mass_fraction * self.m_star / self.t_b;
        Ok([
            Layer {
                thickness: self.t_m,
                n_elems: 1,
                material: Material::new(rho_m, e_m, 0.0)?,
            },
            Layer {
                thickness: self.t_b,
                n_elems: 2,
                material: Material::new(rho_b, e_b, 0.0)?,
            },
        ])
    }

    /// Series stiffness per area of the two layers (Eq. 23).
    pub fn series_stiffness(&self) -> Result<f64, StructureError> {
        let l = self.layers()?;
        Ok(1.0 / l.iter().map(|l| l.thickness / l.material.e).sum::<f64>())
    }

    /// The mesh: base fixed, edge held vertically.
    pub fn mesh(&self) -> Result<(Mesh, Vec<Material>), StructureError> {
        layered_wall(
            self.radius,
            self.n_radial,
            &self.layers()?,
            EdgeCondition::VerticalFixed,
        )
    }
}

/// The Shima et al. composite wall (docs/PHYSICS.md, "Validation cases", scene `shima_composite`):
/// nitrile of thickness `t_r` (rho 1.39, E 0.325, nu 0.49, 4 elements) on foam (rho 0.024, E 0.118,
/// nu 0.30, t_f = 5.714, 8 elements), 40 radial elements to R_c = 5.714, base fixed, edge free.
pub fn shima_wall(t_r: f64) -> Result<(Mesh, Vec<Material>), StructureError> {
    let layers = [
        Layer {
            thickness: t_r,
            n_elems: 4,
            material: Material::new(1.39, 0.325, 0.49)?,
        },
        Layer {
            thickness: 5.714,
            n_elems: 8,
            material: Material::new(0.024, 0.118, 0.30)?,
        },
    ];
    layered_wall(5.714, 40, &layers, EdgeCondition::Free)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layered_wall_layout() {
        let (m, mats) = DzWallParams::default().mesh().unwrap();
        assert_eq!(mats.len(), 2);
        assert_eq!(m.n_nodes(), 4 * 21);
        assert_eq!(m.elements.len(), 60);
        assert_eq!(m.wetted.len(), 21);
        assert!(m.fix_r[0] && !m.fix_z[0]);
        assert!(m.fix_z[20] && !m.fix_r[20]);
        assert!(m.fix_r[3 * 21 + 5] && m.fix_z[3 * 21 + 5]);
        for n in m.node_normals() {
            assert!((n[0]).abs() < 1e-15 && (n[1] - 1.0).abs() < 1e-15);
        }
        let e = layered_wall(
            -1.0,
            3,
            &DzWallParams::default().layers().unwrap(),
            EdgeCondition::Free,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("radius") && e.contains("-1"), "{e}");
    }

    #[test]
    fn sphere_density_from_m_star() {
        let rho = sphere_density_for_m_star(226.0, 4.0, 0.075, 1.0, 1.0).unwrap();
        let back = rho * (64.0 - 3.925_f64.powi(3));
        assert!((back - 226.0).abs() < 1e-12);
        assert!(sphere_density_for_m_star(226.0, 4.0, 5.0, 1.0, 1.0).is_err());
    }

    #[test]
    fn sphere_normals_are_radial() {
        let m = spherical_shell(4.0, 0.075, 60, 1).unwrap();
        let ns = m.node_normals();
        for (j, &v) in m.wetted.iter().enumerate() {
            let (er, ez) = (m.r[v] / 4.0, (m.z[v] + 4.0) / 4.0);
            assert!(
                (ns[j][0] - er).abs() < 1e-12 && (ns[j][1] - ez).abs() < 1e-12,
                "{j}"
            );
        }
        assert_eq!(ns[0], [0.0, 1.0]);
        assert_eq!(ns[60], [0.0, -1.0]);
    }
}
