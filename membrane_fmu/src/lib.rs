//! The membrane FMU (`bubble_membrane`): the whole crate is this export line.
#![forbid(unsafe_code)]
fmi2_slave::export_fmu!(structure::fmu::MembraneFmu);
