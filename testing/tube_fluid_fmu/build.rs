//! The FMU link step of the export layer: only the fmi2* symbols exported, stripped in release.
include!("../../crates/fmi2_slave/fmu_build.rs");
