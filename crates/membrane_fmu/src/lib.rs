//! The membrane FMU (`bubble_membrane`): the whole crate is this export line.
fmi2_slave::export_fmu!(structure::fmu::MembraneFmu);
