//! The bubble FMU (`bubble_fluid`): the whole crate is this export line.
fmi2_slave::export_fmu!(fluid::fmu::FluidFmu);
