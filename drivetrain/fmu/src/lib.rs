//! `Drivetrain.so`: the 34 FMI 2.0 co-simulation functions for the
//! drivetrain model, defined by the shared FMI layer. The model and its
//! `Fmi2Model` implementation are in the `drivetrain` crate.
// The standard's C names are kept as they are.
#![allow(non_snake_case)]

fmi2_export::export_fmi2!(drivetrain::Drivetrain);
