//! The exported functions and C types of both versions against the
//! standard's headers as bindgen generates them (fmi-sys, features `fmi2`
//! and `fmi3`). Most checks are coercions in constants: a mismatch fails
//! to compile these tests.

/// `fmu::$name` coerces to `standard::${name}TYPE` (an `Option` of the
/// `unsafe extern "C" fn` type of the header's typedef), with `fmu` and
/// `standard` the modules of the invoking test.
macro_rules! same_type {
    ($($name:ident => $typedef:ident),* $(,)?) => {
        $(
            #[allow(dead_code)]
            const _: standard::$typedef = Some(fmu::$name);
        )*
        /// The names checked, for the completeness test.
        const CHECKED: &[&str] = &[$(stringify!($name)),*];
    };
}

/// The struct types `$ours` and `$theirs` have the same size and each
/// listed field at the same offset.
macro_rules! same_layout {
    ($ours:ty, $theirs:ty: $($field:ident),* $(,)?) => {
        assert_eq!(std::mem::size_of::<$ours>(), std::mem::size_of::<$theirs>());
        $(
            assert_eq!(
                std::mem::offset_of!($ours, $field),
                std::mem::offset_of!($theirs, $field),
                stringify!($field),
            );
        )*
    };
}

/// The functions checked are those of the standard, each once.
fn assert_same_functions(checked: &[&str], standard: &[&str]) {
    let mut checked = checked.to_vec();
    checked.sort_unstable();
    let mut standard = standard.to_vec();
    standard.sort_unstable();
    assert_eq!(checked, standard);
}

mod fmi2;
mod fmi3;
