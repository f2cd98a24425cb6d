//! The oscillator test model as an FMU: the whole crate is this one line.
fmi2_slave::export_fmu!(oscillator::Oscillator);
