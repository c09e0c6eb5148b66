//! `BearingRotor.so`: the FMI 2.0 and the FMI 3.0 functions (Co-Simulation
//! and Model Exchange) of the bearing-rotor simulation, defined by the
//! shared FMI layer `fmi2-export` over [`model::BearingRotor`], what the
//! simulation is to that layer. The two versions' functions have distinct
//! names, so one library serves both FMUs. The simulation itself
//! (`bearing-rotor`) links no FMI code.

pub mod model;

fmi2_export::export_fmi2!(model::BearingRotor);
fmi2_export::export_fmi3!(model::BearingRotor);
