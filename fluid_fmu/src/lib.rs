//! The bubble FMU (`bubble_fluid`): the whole crate is this export line.
#![forbid(unsafe_code)]
fmi2_slave::export_fmu!(fluid::fmu::FluidFmu);
