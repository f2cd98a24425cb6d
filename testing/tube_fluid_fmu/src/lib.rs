//! Participant A of the elastic-tube benchmark (the 1-D fluid) as an FMU, model identifier
//! `tube_fluid`: the whole crate is this one line.
fmi2_slave::export_fmu!(benchmarks::elastic_tube::TubeFluid);
