//! The scalar Real outputs ([`FluidOutput`]) and how each is read from the diagnostics.

use super::*;

fmi2_slave::outputs! {
    /// The scalar Real outputs, in value-reference order from 1000 (the typed diagnostics the
    /// master records: [`FluidOutput::ALL`] is the one name table).
    pub enum FluidOutput {
        /// height of the bubble's north pole
        ZNorth,
        /// height of the bubble's south pole
        ZSouth,
        /// bubble volume
        Volume,
        /// pressure in the bubble
        PGas,
        /// largest fluid speed on the bubble
        SpeedMax,
        /// equivalent radius (3V/(4 pi))^(1/3)
        REq,
        /// the model's next step by its step rule
        DtNext,
        /// height where the poles met (before the collapse: the mid-point of the poles)
        CollapseHeight,
        /// time when the poles met (before the collapse: the current time)
        CollapseTime,
        /// height of the bubble's centroid
        ZCentroid,
        /// +1 jet upward, -1 downward, 0 none yet
        JetDirection,
        /// how the bubble's run ended: 0 running or failed, 1 poles met, 2 minimum volume reached, 3 contact with the wall, 4 with the sphere, 5 with the structure
        EndState,
        /// total energy of bubble and fluid, KE + p_inf V + gas energy (- the hydrostatic work with gravity); conserved without a structure
        Energy,
        /// time over which the collapse time and height were extrapolated from the last valid state (0 when measured)
        CollapseExtrapolated,
        /// axial velocity of the north pole (positive up)
        WNorth,
        /// axial velocity of the south pole (positive up)
        WSouth,
        /// speed of the pole leading the collapse, max(-w_north, w_south, 0): at the last state before the poles meet, the jet speed at impact
        JetSpeed,
        /// axial Kelvin impulse of the bubble, rho * integral(phi n_z dS), n out of the fluid (into the bubble); positive up
        KelvinImpulseZ,
    }
}

impl FluidOutput {
    pub(super) fn of(self, d: &Diagnostics, dt_next: f64, end_state: u8) -> f64 {
        match self {
            FluidOutput::ZNorth => d.z_north,
            FluidOutput::ZSouth => d.z_south,
            FluidOutput::Volume => d.volume,
            FluidOutput::PGas => d.p_gas,
            FluidOutput::SpeedMax => d.speed_max,
            FluidOutput::REq => d.r_eq,
            FluidOutput::DtNext => dt_next,
            FluidOutput::CollapseHeight => d.collapse_height,
            FluidOutput::CollapseTime => d.collapse_time,
            FluidOutput::ZCentroid => d.centroid_z,
            FluidOutput::JetDirection => match d.jet {
                JetDirection::Up => 1.0,
                JetDirection::Down => -1.0,
                JetDirection::None => 0.0,
            },
            FluidOutput::EndState => f64::from(end_state),
            FluidOutput::Energy => d.energy,
            FluidOutput::CollapseExtrapolated => d.collapse_extrapolated,
            FluidOutput::WNorth => d.w_north,
            FluidOutput::WSouth => d.w_south,
            FluidOutput::JetSpeed => d.jet_speed,
            FluidOutput::KelvinImpulseZ => d.kelvin_impulse_z,
        }
    }
}
