//! How a bubble's run ends: the one definition of the named ends, their texts and the codes of
//! the fluid FMU's `end_state` output, which the FMU writes and a master reads back.

use super::params::Boundary;
use super::state::Status;

/// A named end of the bubble's run (a physical end, not a failure).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BubbleEnd {
    /// The poles met: the jet pierced the bubble (code 1).
    PolesMet,
    /// The equivalent radius reached its minimum, or fell below `numerics.r_eq_end` (code 2).
    MinimumVolume,
    /// The surface reached a boundary (codes 3 - 5).
    Contact(Body),
}

/// What a bubble in contact touched.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Body {
    /// A rigid wall (code 3).
    Wall,
    /// A rigid sphere (code 4).
    Sphere,
    /// The compliant structure (code 5).
    Structure,
}

impl BubbleEnd {
    /// Every named end, in code order.
    pub const ALL: [BubbleEnd; 5] = [
        BubbleEnd::PolesMet,
        BubbleEnd::MinimumVolume,
        BubbleEnd::Contact(Body::Wall),
        BubbleEnd::Contact(Body::Sphere),
        BubbleEnd::Contact(Body::Structure),
    ];

    /// The named end of a run near `boundary` that has `status` (`None` while it runs or after a
    /// failure). A free field has nothing to reach, so its contact has no name.
    pub fn of(boundary: &Boundary, status: Status) -> Option<Self> {
        Some(match status {
            Status::Collapsed => BubbleEnd::PolesMet,
            Status::MinimumVolume => BubbleEnd::MinimumVolume,
            Status::Contact => BubbleEnd::Contact(match boundary {
                Boundary::RigidWall { .. } => Body::Wall,
                Boundary::RigidSphere { .. } => Body::Sphere,
                Boundary::CompliantPatch { .. } | Boundary::CompliantSphere { .. } => {
                    Body::Structure
                }
                Boundary::FreeField => return None,
            }),
            Status::Running | Status::Failed(_) => return None,
        })
    }

    /// The `end_state` output's value: 1 - 5 (0 is "running, or failed").
    pub const fn code(self) -> u8 {
        match self {
            BubbleEnd::PolesMet => 1,
            BubbleEnd::MinimumVolume => 2,
            BubbleEnd::Contact(Body::Wall) => 3,
            BubbleEnd::Contact(Body::Sphere) => 4,
            BubbleEnd::Contact(Body::Structure) => 5,
        }
    }

    /// The end an `end_state` value names (`None` for 0 and values no end has).
    pub fn from_code(code: f64) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|e| f64::from(e.code()) == code.round())
    }

    /// The text the FMU logs and the master writes as the run's end reason.
    pub const fn text(self) -> &'static str {
        match self {
            BubbleEnd::PolesMet => "collapsed: the poles met",
            BubbleEnd::MinimumVolume => "collapsed: minimum volume reached",
            BubbleEnd::Contact(Body::Wall) => "contact: the bubble reached the wall",
            BubbleEnd::Contact(Body::Sphere) => "contact: the bubble reached the sphere",
            BubbleEnd::Contact(Body::Structure) => "contact: the bubble reached the structure",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_code_decodes_to_its_end_and_nothing_else_does() {
        for e in BubbleEnd::ALL {
            assert_eq!(BubbleEnd::from_code(f64::from(e.code())), Some(e));
        }
        for c in [0.0, 6.0, -1.0, f64::NAN] {
            assert_eq!(BubbleEnd::from_code(c), None, "{c}");
        }
        let texts: std::collections::BTreeSet<_> = BubbleEnd::ALL.map(BubbleEnd::text).into();
        assert_eq!(texts.len(), BubbleEnd::ALL.len(), "one text per end");
    }

    #[test]
    fn a_free_field_contact_is_not_named_a_wall() {
        assert_eq!(BubbleEnd::of(&Boundary::FreeField, Status::Contact), None);
        assert_eq!(
            BubbleEnd::of(&Boundary::FreeField, Status::Collapsed),
            Some(BubbleEnd::PolesMet)
        );
    }
}
