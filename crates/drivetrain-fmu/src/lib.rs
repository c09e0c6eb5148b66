//! `Drivetrain.so`: the FMI 2.0 and the FMI 3.0 co-simulation functions
//! for the drivetrain model, defined by the shared FMI layer; one library
//! serves both FMUs, as the functions of the two versions have distinct
//! names. The model and its `Fmi2Model` implementation are in the
//! `drivetrain` crate.
fmi2_export::export_fmi2!(drivetrain::Drivetrain);
fmi2_export::export_fmi3!(drivetrain::Drivetrain);
