//! Participant B of the two-mass benchmark (mass 2) as an FMU, model identifier `two_mass_b`:
//! the whole crate is this one line.
fmi2_slave::export_fmu!(benchmarks::two_mass::TwoMassB);
