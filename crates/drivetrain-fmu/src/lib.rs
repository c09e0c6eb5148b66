//! `Drivetrain.so`: the FMI 2.0 and the FMI 3.0 co-simulation functions
//! for the drivetrain model, defined by the shared FMI layer over
//! [`model::DrivetrainFmu`]; one library serves both FMUs, as the
//! functions of the two versions have distinct names. The model itself
//! (`drivetrain`) links no FMI code.

pub mod model;

fmi2_export::export_fmi2!(model::DrivetrainFmu);
fmi2_export::export_fmi3!(model::DrivetrainFmu);
