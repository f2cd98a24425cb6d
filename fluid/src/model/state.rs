//! The integrated state ([`FluidState`]: geometry, potentials, time), the run's bookkeeping
//! beside it ([`RunHistory`]: extrema of the equivalent radius, the collapse record), the run
//! status and the byte serialisation of both (FMU states).

use super::collapse::{Collapse, JetDirection};
use crate::error::{FluidError, SurfaceFailure};

/// Run status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Steps can continue.
    Running,
    /// The poles met (see [`Collapse`]).
    Collapsed,
    /// The surface became invalid; the state is the last valid one.
    Failed(SurfaceFailure),
}

/// What a run has seen so far, beside the integrated state: the extrema of the equivalent radius
/// and the collapse record. The stepper only appends to it; nothing in it feeds back into the
/// time integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunHistory {
    /// Collapse, once the poles met (or projected after a surface failure).
    pub collapse: Option<Collapse>,
    /// Largest equivalent radius so far and its time.
    pub r_eq_max: (f64, f64),
    /// Smallest equivalent radius so far (the start included) and its time.
    pub r_eq_min: (f64, f64),
}

impl RunHistory {
    /// The history of a run starting at time `t0` with equivalent radius `r_eq0`.
    pub fn new(r_eq0: f64, t0: f64) -> Self {
        RunHistory {
            collapse: None,
            r_eq_max: (r_eq0, t0),
            r_eq_min: (r_eq0, t0),
        }
    }

    /// Note the equivalent radius `r_eq` at time `t` (a new extremum replaces the old one only
    /// when strictly beyond it).
    pub fn record_r_eq(&mut self, r_eq: f64, t: f64) {
        if r_eq > self.r_eq_max.0 {
            self.r_eq_max = (r_eq, t);
        }
        if r_eq < self.r_eq_min.0 {
            self.r_eq_min = (r_eq, t);
        }
    }
}

/// The evolving state: what the time integration reads and writes, plus the run's
/// [`RunHistory`] and status; cheap to clone (a few vectors of node values).
#[derive(Debug, Clone, PartialEq)]
pub struct FluidState {
    /// Time.
    pub t: f64,
    /// Bubble node radii, north to south pole.
    pub r: Vec<f64>,
    /// Bubble node heights.
    pub z: Vec<f64>,
    /// Potential on the bubble nodes.
    pub phi: Vec<f64>,
    /// `dphi/dn` on the bubble nodes (n into the bubble), consistent with `r, z, phi`.
    pub dphidn: Vec<f64>,
    /// Potential on all structure nodes (rigid or compliant).
    pub phi_struct: Vec<f64>,
    /// Interface potential at the previous step (finite-difference pressure).
    pub phi_if_prev: Vec<f64>,
    /// Interface absolute pressure.
    pub p_if: Vec<f64>,
    /// Interface normal velocity used in the last solve (positive into the fluid).
    pub vn: Vec<f64>,
    /// Initial bubble volume (gas law).
    pub v0: f64,
    /// Steps taken.
    pub steps: u64,
    /// Last step size.
    pub dt_last: f64,
    /// Status.
    pub status: Status,
    /// The run's bookkeeping (not integrated).
    pub history: RunHistory,
}

const STATE_MAGIC: &[u8; 4] = b"FLST";
const STATE_VERSION: u32 = 1;

impl FluidState {
    /// Serialize the state and its history (little endian, magic `FLST` and a version tag).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(
            64 + 8 * (5 * self.r.len() + 4 * self.p_if.len() + self.phi_struct.len()),
        );
        b.extend_from_slice(STATE_MAGIC);
        b.extend_from_slice(&STATE_VERSION.to_le_bytes());
        let f = |b: &mut Vec<u8>, v: f64| b.extend_from_slice(&v.to_le_bytes());
        let arr = |b: &mut Vec<u8>, a: &[f64]| {
            b.extend_from_slice(&(a.len() as u64).to_le_bytes());
            for v in a {
                b.extend_from_slice(&v.to_le_bytes());
            }
        };
        f(&mut b, self.t);
        for a in [
            &self.r,
            &self.z,
            &self.phi,
            &self.dphidn,
            &self.phi_struct,
            &self.phi_if_prev,
            &self.p_if,
            &self.vn,
        ] {
            arr(&mut b, a);
        }
        f(&mut b, self.v0);
        b.extend_from_slice(&self.steps.to_le_bytes());
        f(&mut b, self.dt_last);
        let (st, sub) = match self.status {
            Status::Running => (0u8, 0u8),
            Status::Collapsed => (1, 0),
            Status::Failed(r) => (2, r as u8),
        };
        b.push(st);
        b.push(sub);
        match self.history.collapse {
            None => b.push(0),
            Some(c) => {
                b.push(1);
                f(&mut b, c.t_c);
                f(&mut b, c.z_c);
                b.push(match c.jet {
                    JetDirection::None => 0,
                    JetDirection::Up => 1,
                    JetDirection::Down => 2,
                });
                b.push(c.projected as u8);
            }
        }
        for v in [
            self.history.r_eq_max.0,
            self.history.r_eq_max.1,
            self.history.r_eq_min.0,
            self.history.r_eq_min.1,
        ] {
            f(&mut b, v);
        }
        b
    }

    /// Read a state written by [`FluidState::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, FluidError> {
        let mut rd = Reader { b: bytes, pos: 0 };
        if rd.take(4)? != STATE_MAGIC {
            return Err(FluidError::Deserialize(
                "bad magic (not a fluid state)".into(),
            ));
        }
        let ver = u32::from_le_bytes(rd.take(4)?.try_into().expect("4 bytes"));
        if ver != STATE_VERSION {
            return Err(FluidError::Deserialize(format!(
                "version {ver}, expected {STATE_VERSION}"
            )));
        }
        let t = rd.f64()?;
        let mut arrs: [Vec<f64>; 8] = Default::default();
        for a in arrs.iter_mut() {
            *a = rd.arr()?;
        }
        let v0 = rd.f64()?;
        let steps = u64::from_le_bytes(rd.take(8)?.try_into().expect("8 bytes"));
        let dt_last = rd.f64()?;
        let st = rd.take(2)?;
        let failures = [
            SurfaceFailure::NonFinite,
            SurfaceFailure::AxisCrossing,
            SurfaceFailure::SelfIntersection,
            SurfaceFailure::WallCrossing,
            SurfaceFailure::SphereCrossing,
            SurfaceFailure::SingularMatrix,
        ];
        let status = match (st[0], st[1]) {
            (0, _) => Status::Running,
            (1, _) => Status::Collapsed,
            (2, k) if (k as usize) < failures.len() => Status::Failed(failures[k as usize]),
            other => return Err(FluidError::Deserialize(format!("bad status {other:?}"))),
        };
        let collapse = match rd.take(1)?[0] {
            0 => None,
            1 => {
                let t_c = rd.f64()?;
                let z_c = rd.f64()?;
                let jet = match rd.take(1)?[0] {
                    0 => JetDirection::None,
                    1 => JetDirection::Up,
                    2 => JetDirection::Down,
                    k => return Err(FluidError::Deserialize(format!("bad jet tag {k}"))),
                };
                let projected = rd.take(1)?[0] != 0;
                Some(Collapse {
                    t_c,
                    z_c,
                    jet,
                    projected,
                })
            }
            k => return Err(FluidError::Deserialize(format!("bad collapse tag {k}"))),
        };
        let e = [rd.f64()?, rd.f64()?, rd.f64()?, rd.f64()?];
        if rd.pos != bytes.len() {
            return Err(FluidError::Deserialize("trailing bytes".into()));
        }
        let [r, z, phi, dphidn, phi_struct, phi_if_prev, p_if, vn] = arrs;
        let n = r.len();
        if z.len() != n
            || phi.len() != n
            || dphidn.len() != n
            || phi_if_prev.len() != p_if.len()
            || vn.len() != p_if.len()
        {
            return Err(FluidError::Deserialize("inconsistent array lengths".into()));
        }
        Ok(FluidState {
            t,
            r,
            z,
            phi,
            dphidn,
            phi_struct,
            phi_if_prev,
            p_if,
            vn,
            v0,
            steps,
            dt_last,
            status,
            history: RunHistory {
                collapse,
                r_eq_max: (e[0], e[1]),
                r_eq_min: (e[2], e[3]),
            },
        })
    }
}

struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], FluidError> {
        if self.pos + n > self.b.len() {
            return Err(FluidError::Deserialize("truncated".into()));
        }
        let s = &self.b[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn f64(&mut self) -> Result<f64, FluidError> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn arr(&mut self) -> Result<Vec<f64>, FluidError> {
        let n = u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")) as usize;
        if n > (self.b.len() - self.pos) / 8 {
            return Err(FluidError::Deserialize(
                "array length beyond the data".into(),
            ));
        }
        (0..n).map(|_| self.f64()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A state with every field distinct and non-trivial (3 bubble nodes, 2 interface nodes,
    /// 4 structure nodes).
    fn sample(status: Status, collapse: Option<Collapse>) -> FluidState {
        FluidState {
            t: 0.125,
            r: vec![0.0, 0.5, 0.0],
            z: vec![1.5, 1.0, 0.5],
            phi: vec![-0.25, -0.26, -0.27],
            dphidn: vec![0.1, -0.2, 0.3],
            phi_struct: vec![1e-3, 2e-3, -3e-3, 4e-300],
            phi_if_prev: vec![5.0, -6.0],
            p_if: vec![1.01, 0.99],
            vn: vec![-1e-9, f64::MIN_POSITIVE],
            v0: 0.268,
            steps: u64::MAX - 7,
            dt_last: 3.5e-5,
            status,
            history: RunHistory {
                collapse,
                r_eq_max: (0.99, 0.9),
                r_eq_min: (0.088, 1.86),
            },
        }
    }

    #[test]
    fn bytes_round_trip_every_status_and_collapse() {
        let collapses = [
            None,
            Some(Collapse {
                t_c: 1.864,
                z_c: 1.5,
                jet: JetDirection::Up,
                projected: false,
            }),
            Some(Collapse {
                t_c: -0.0,
                z_c: 2.0,
                jet: JetDirection::Down,
                projected: true,
            }),
            Some(Collapse {
                t_c: 1.0,
                z_c: -2.0,
                jet: JetDirection::None,
                projected: true,
            }),
        ];
        let mut statuses = vec![Status::Running, Status::Collapsed];
        statuses.extend(
            [
                SurfaceFailure::NonFinite,
                SurfaceFailure::AxisCrossing,
                SurfaceFailure::SelfIntersection,
                SurfaceFailure::WallCrossing,
                SurfaceFailure::SphereCrossing,
                SurfaceFailure::SingularMatrix,
            ]
            .map(Status::Failed),
        );
        for status in statuses {
            for collapse in collapses {
                let s = sample(status, collapse);
                let b = s.to_bytes();
                let back = FluidState::from_bytes(&b).unwrap();
                assert_eq!(back, s);
                // bit for bit, signs of zero included
                assert_eq!(back.to_bytes(), b);
                assert_eq!(back.history, s.history);
            }
        }
    }

    #[test]
    fn bytes_round_trip_without_interface() {
        let mut s = sample(Status::Running, None);
        s.phi_struct.clear();
        s.phi_if_prev.clear();
        s.p_if.clear();
        s.vn.clear();
        assert_eq!(FluidState::from_bytes(&s.to_bytes()).unwrap(), s);
    }

    #[test]
    fn bad_bytes_are_errors() {
        let b = sample(Status::Collapsed, None).to_bytes();
        let err = |bytes: &[u8]| match FluidState::from_bytes(bytes) {
            Err(FluidError::Deserialize(m)) => m,
            other => panic!("expected Deserialize, got {other:?}"),
        };
        assert!(err(b"nope").contains("magic"));
        assert!(err(b"FLST").contains("truncated"));
        for cut in [8, 20, b.len() - 1] {
            assert!(FluidState::from_bytes(&b[..cut]).is_err(), "cut at {cut}");
        }
        let mut v = b.clone();
        v[4] = 9;
        assert!(err(&v).contains("version"));
        let mut v = b.clone();
        v.push(0);
        assert!(err(&v).contains("trailing"));
        // the status byte follows t, 8 arrays, v0, steps and dt_last
        let arrays = 8 * 8 + 8 * (3 * 4 + 4 + 3 * 2);
        let at = 8 + 8 + arrays + 24;
        assert_eq!(b[at], 1);
        let mut v = b.clone();
        v[at] = 7;
        assert!(err(&v).contains("status"));
        let mut v = b.clone();
        v[at + 2] = 5;
        assert!(err(&v).contains("collapse tag"));
        // z one value short: the lengths no longer agree
        let mut s = sample(Status::Running, None);
        s.z.pop();
        assert!(err(&s.to_bytes()).contains("inconsistent"));
        // an array length beyond the data
        let mut v = b.clone();
        v[16..24].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(err(&v).contains("beyond"));
    }

    #[test]
    fn history_keeps_strict_extrema() {
        let mut h = RunHistory::new(0.4, 0.0);
        assert_eq!(h.collapse, None);
        assert_eq!((h.r_eq_max, h.r_eq_min), ((0.4, 0.0), (0.4, 0.0)));
        h.record_r_eq(0.5, 1.0);
        h.record_r_eq(0.5, 2.0); // equal: the first time stays
        h.record_r_eq(0.45, 3.0);
        assert_eq!(h.r_eq_max, (0.5, 1.0));
        assert_eq!(h.r_eq_min, (0.4, 0.0));
        h.record_r_eq(0.1, 4.0);
        h.record_r_eq(0.2, 5.0);
        assert_eq!(h.r_eq_min, (0.1, 4.0));
        assert_eq!(h.r_eq_max, (0.5, 1.0));
    }
}
