//! [`forward_exports!`]: the exported functions of both versions that
//! are one call of a generic function, written once for
//! [`export_fmi2!`](crate::export_fmi2) and
//! [`export_fmi3!`](crate::export_fmi3).

/// Defines `#[no_mangle] extern "C"` functions in the invoking crate.
/// `@forward` lists functions, each with its C signature, that call the
/// generic function of their own name in the module `[$module]` for the
/// model `$model`; `@forward_with` does the same for a group that shares
/// its leading arguments and result (those once, then each function's
/// own); `@export` defines one function from its signature and the call
/// that does its work.
///
/// Not for model crates: they invoke `export_fmi2!` and `export_fmi3!`.
#[doc(hidden)]
#[macro_export]
macro_rules! forward_exports {
    // One function at a time, so that the module's path can be repeated
    // in each.
    (@forward [$($module:tt)*] $model:ty:
        $(#[$doc:meta])*
        fn $name:ident($($arg:ident: $t:ty),* $(,)?) $(-> $ret:ty)?;
        $($rest:tt)*
    ) => {
        $crate::forward_exports!(@export
            $(#[$doc])*
            fn $name($($arg: $t),*) $(-> $ret)?
            => $($module)*::$name::<$model>($($arg),*)
        );
        $crate::forward_exports!(@forward [$($module)*] $model: $($rest)*);
    };
    (@forward [$($module:tt)*] $model:ty:) => {};

    (@forward_with [$($module:tt)*] $model:ty, [$($lead:tt)*] -> $ret:ty;
        $(#[$doc:meta])*
        fn $name:ident($($arg:tt)*);
        $($rest:tt)*
    ) => {
        $crate::forward_exports!(@forward [$($module)*] $model:
            $(#[$doc])* fn $name($($lead)* $($arg)*) -> $ret;
        );
        $crate::forward_exports!(@forward_with [$($module)*] $model, [$($lead)*] -> $ret; $($rest)*);
    };
    (@forward_with [$($module:tt)*] $model:ty, [$($lead:tt)*] -> $ret:ty;) => {};

    (@export
        $(#[$doc:meta])*
        fn $name:ident($($arg:ident: $t:ty),* $(,)?) $(-> $ret:ty)?
        => $call:expr
    ) => {
        $(#[$doc])*
        ///
        /// # Safety
        /// See the standard.
        #[no_mangle]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name($($arg: $t),*) $(-> $ret)? {
            // SAFETY: the master's guarantees are those of the callee.
            unsafe { $call }
        }
    };
}
