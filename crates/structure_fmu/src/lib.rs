//! The finite-element structure FMU (`bubble_structure`): the whole crate is this export line.
fmi2_slave::export_fmu!(structure::fmu::FeStructureFmu);
