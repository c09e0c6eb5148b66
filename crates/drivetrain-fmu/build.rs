//! The FMU's shared library must need nothing beyond glibc (see
//! `fmu_build::link_unwinder_statically`).
fn main() {
    fmu_build::link_unwinder_statically();
}
