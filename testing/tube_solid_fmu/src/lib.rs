//! Participant B of the elastic-tube benchmark (the tube law) as an FMU, model identifier
//! `tube_solid`: the whole crate is this one line.
fmi2_slave::export_fmu!(benchmarks::elastic_tube::TubeSolid);
