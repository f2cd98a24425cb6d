//! The fluid state in the one FMU-state format of `fmi2_slave::bytes` (the numerics stay free
//! of the FMI layer, so the encoding lives here, in the adapter). Inside the sealed envelope
//! (model identity, format version, checksum) every field is written in declaration order.

use crate::error::SurfaceFailure;
use crate::model::{Collapse, FluidState, JetDirection, RunHistory, Status};
use crate::spherical::SphericalState;
use fmi2_slave::bytes::{Decode, Encode, Reader, Writer};

/// The surface failures in their byte order (append new ones at the end).
const FAILURES: [SurfaceFailure; 6] = [
    SurfaceFailure::NonFinite,
    SurfaceFailure::AxisCrossing,
    SurfaceFailure::SelfIntersection,
    SurfaceFailure::WallCrossing,
    SurfaceFailure::SphereCrossing,
    SurfaceFailure::SingularMatrix,
];

impl Encode for FluidState {
    fn encode(&self, w: &mut Writer) {
        w.f64(self.t);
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
            w.f64s(a);
        }
        w.f64(self.v0)
            .u64(self.steps)
            .f64(self.dt_last)
            .f64(self.dt_proposal);
        put_status(w, self.status);
        put_history(w, &self.history);
    }
}

fn put_status(w: &mut Writer, status: Status) {
    match status {
        Status::Running => w.u8(0),
        Status::Collapsed => w.u8(1),
        Status::Failed(f) => {
            let k = FAILURES.iter().position(|x| *x == f).unwrap_or(0);
            w.u8(2).u8(k as u8)
        }
        Status::MinimumVolume => w.u8(3),
        Status::Contact => w.u8(4),
    };
}

fn put_history(w: &mut Writer, h: &RunHistory) {
    match h.collapse {
        None => w.u8(0),
        Some(c) => w
            .u8(1)
            .f64(c.t_c)
            .f64(c.z_c)
            .u8(match c.jet {
                JetDirection::None => 0,
                JetDirection::Up => 1,
                JetDirection::Down => 2,
            })
            .u8(c.projected as u8),
    };
    w.f64(h.r_eq_max.0)
        .f64(h.r_eq_max.1)
        .f64(h.r_eq_min.0)
        .f64(h.r_eq_min.1)
        .u64(h.smoothings)
        .u64(h.rejected);
}

fn get_status(r: &mut Reader<'_>) -> Result<Status, String> {
    Ok(match r.u8()? {
        0 => Status::Running,
        1 => Status::Collapsed,
        2 => {
            let k = r.u8()? as usize;
            Status::Failed(*FAILURES.get(k).ok_or(format!("bad surface failure {k}"))?)
        }
        3 => Status::MinimumVolume,
        4 => Status::Contact,
        b => return Err(format!("bad status {b}")),
    })
}

fn get_history(r: &mut Reader<'_>) -> Result<RunHistory, String> {
    let collapse = match r.u8()? {
        0 => None,
        1 => {
            let (t_c, z_c) = (r.f64()?, r.f64()?);
            let jet = match r.u8()? {
                0 => JetDirection::None,
                1 => JetDirection::Up,
                2 => JetDirection::Down,
                k => return Err(format!("bad jet tag {k}")),
            };
            let projected = match r.u8()? {
                0 => false,
                1 => true,
                k => return Err(format!("bad projected flag {k}")),
            };
            Some(Collapse {
                t_c,
                z_c,
                jet,
                projected,
            })
        }
        k => return Err(format!("bad collapse tag {k}")),
    };
    let e = [r.f64()?, r.f64()?, r.f64()?, r.f64()?];
    Ok(RunHistory {
        collapse,
        r_eq_max: (e[0], e[1]),
        r_eq_min: (e[2], e[3]),
        smoothings: r.u64()?,
        rejected: r.u64()?,
    })
}

impl Decode for FluidState {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        let t = r.f64()?;
        let mut arrs: [Vec<f64>; 8] = Default::default();
        for a in arrs.iter_mut() {
            *a = r.f64s()?;
        }
        let (v0, steps, dt_last, dt_proposal) = (r.f64()?, r.u64()?, r.f64()?, r.f64()?);
        let status = get_status(r)?;
        let history = get_history(r)?;
        let [rr, z, phi, dphidn, phi_struct, phi_if_prev, p_if, vn] = arrs;
        let n = rr.len();
        if z.len() != n
            || phi.len() != n
            || dphidn.len() != n
            || phi_if_prev.len() != p_if.len()
            || vn.len() != p_if.len()
        {
            return Err("inconsistent array lengths in the fluid state".into());
        }
        Ok(FluidState {
            t,
            r: rr,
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
            dt_proposal,
            status,
            history,
        })
    }
}

impl Encode for SphericalState {
    fn encode(&self, w: &mut Writer) {
        w.f64(self.t);
        for x in self.y {
            w.f64(x);
        }
        w.f64(self.v0)
            .u64(self.steps)
            .f64(self.dt_next)
            .f64(self.dt_last)
            .f64(self.h_last);
        put_status(w, self.status);
        put_history(w, &self.history);
        for a in [&self.phi_struct, &self.p_if, &self.vn] {
            w.f64s(a);
        }
    }
}

impl Decode for SphericalState {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        let t = r.f64()?;
        let y = [r.f64()?, r.f64()?, r.f64()?, r.f64()?];
        let (v0, steps, dt_next) = (r.f64()?, r.u64()?, r.f64()?);
        let (dt_last, h_last) = (r.f64()?, r.f64()?);
        let status = get_status(r)?;
        let history = get_history(r)?;
        let (phi_struct, p_if, vn) = (r.f64s()?, r.f64s()?, r.f64s()?);
        if vn.len() != p_if.len() {
            return Err("inconsistent array lengths in the spherical state".into());
        }
        Ok(SphericalState {
            t,
            y,
            v0,
            steps,
            dt_next,
            dt_last,
            h_last,
            status,
            history,
            phi_struct,
            p_if,
            vn,
        })
    }
}

/// The state as bytes of the FMU-state format (without the envelope): for tests and tools that
/// compare states bit for bit.
pub fn state_bytes(s: &FluidState) -> Vec<u8> {
    let mut w = Writer::new();
    w.put(s);
    w.finish()
}

/// Read [`state_bytes`] back (the whole input must be one state).
pub fn state_from_bytes(b: &[u8]) -> Result<FluidState, String> {
    let mut r = Reader::new(b);
    let s = r.get()?;
    r.finish()?;
    Ok(s)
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
            dt_proposal: 7.25e-5,
            status,
            history: RunHistory {
                collapse,
                r_eq_max: (0.99, 0.9),
                r_eq_min: (0.088, 1.86),
                smoothings: u64::MAX - 3,
                rejected: 11,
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
        let mut statuses = vec![
            Status::Running,
            Status::Collapsed,
            Status::MinimumVolume,
            Status::Contact,
        ];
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
                let b = state_bytes(&s);
                let back = state_from_bytes(&b).unwrap();
                assert_eq!(back, s);
                // bit for bit, signs of zero included
                assert_eq!(state_bytes(&back), b);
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
        assert_eq!(state_from_bytes(&state_bytes(&s)).unwrap(), s);
    }

    #[test]
    fn bad_bytes_are_errors() {
        let b = state_bytes(&sample(Status::Collapsed, None));
        let err = |bytes: &[u8]| state_from_bytes(bytes).unwrap_err();
        for cut in [0, 8, 20, b.len() - 1] {
            assert!(state_from_bytes(&b[..cut]).is_err(), "cut at {cut}");
        }
        let mut v = b.clone();
        v.push(0);
        assert!(err(&v).contains("trailing"), "{}", err(&v));
        // the status byte follows t, 8 arrays, v0, steps, dt_last and dt_proposal
        let arrays = 8 * 8 + 8 * (3 * 4 + 4 + 3 * 2);
        let at = 8 + arrays + 32;
        assert_eq!(b[at], 1);
        let mut v = b.clone();
        v[at] = 7;
        assert!(err(&v).contains("status"), "{}", err(&v));
        let mut v = b.clone();
        v[at + 1] = 5;
        assert!(err(&v).contains("collapse tag"), "{}", err(&v));
        // z one value short: the lengths no longer agree
        let mut s = sample(Status::Running, None);
        s.z.pop();
        assert!(err(&state_bytes(&s)).contains("inconsistent"));
        // an array length beyond the data
        let mut v = b.clone();
        v[8..16].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(state_from_bytes(&v).is_err());
    }
}
