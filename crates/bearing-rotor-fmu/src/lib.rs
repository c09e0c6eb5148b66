//! `BearingRotor.so`: the FMI 2.0 and the FMI 3.0 functions (Co-Simulation
//! and Model Exchange) of the bearing-rotor simulation, defined by the
//! shared FMI layer `fmi2-export`. The two versions' functions have
//! distinct names, so one library serves both FMUs. What the simulation is
//! to that layer (the `Fmi2Model` implementation) lives in the
//! `bearing-rotor` library, so that its tests can drive it without the
//! exported symbols.
fmi2_export::export_fmi2!(bearing_rotor::Simulation);
fmi2_export::export_fmi3!(bearing_rotor::Simulation);
