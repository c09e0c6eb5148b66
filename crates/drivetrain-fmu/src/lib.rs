//! `Drivetrain.so`: the 34 FMI 2.0 co-simulation functions for the
//! drivetrain model, defined by the shared FMI layer. The model and its
//! `Fmi2Model` implementation are in the `drivetrain` crate.
fmi2_export::export_fmi2!(drivetrain::Drivetrain);
