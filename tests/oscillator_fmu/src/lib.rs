//! The oscillator test model as an FMU: the whole crate is this one line.
#![forbid(unsafe_code)]
fmi2_slave::export_fmu!(oscillator::Oscillator);
