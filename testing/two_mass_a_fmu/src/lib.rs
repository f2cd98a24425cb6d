//! Participant A of the two-mass benchmark (mass 1 and the coupling spring) as an FMU, model
//! identifier `two_mass_a`: the whole crate is this one line.
fmi2_slave::export_fmu!(benchmarks::two_mass::TwoMassA);
