//! [`guarded!`]: the generic functions of both versions that run one
//! body on the instance through the guard, written as rows.

/// Defines each row as a generic function of the standard's name, run
/// through [`with_instance`](crate::guard::with_instance) (NULL check,
/// call logging, state check, panic containment, error state). The header
/// names the instance argument and its type, and the status type; each
/// row gives the function's own arguments after the instance, the states
/// it is allowed in, what its call logs (nothing without `logs`), and its
/// body on the instance. The body may read and write through the
/// arguments' pointers as the row's `# Safety` section allows.
macro_rules! guarded {
    (@describe) => {
        String::new
    };
    (@describe $describe:expr) => {
        || $describe
    };

    ([$instance:ident: $instance_type:ty] -> $status:ty; $(
        $(#[$doc:meta])*
        fn $name:ident($($arg:ident: $t:ty),* $(,)?) in $allowed:path $(, logs $describe:expr)?,
            |$i:pat_param| $body:expr;
    )*) => {
        $(
            $(#[$doc])*
            pub unsafe fn $name<M: $crate::model::Fmi2Model>(
                $instance: $instance_type,
                $($arg: $t),*
            ) -> $status {
                // SAFETY: what the body reads and writes through the
                // arguments is what the caller guarantees (the function's
                // `# Safety` section).
                unsafe {
                    $crate::guard::with_instance::<M>(
                        $instance,
                        stringify!($name),
                        $allowed,
                        $crate::guarded_macro::guarded!(@describe $($describe)?),
                        |$i: &mut $crate::instance::Instance<M>| $body,
                    )
                }
            }
        )*
    };
}

/// Defines getters of a vector of reals as [`guarded!`] rows: the header
/// as `guarded!` takes it, in brackets the instance method that must
/// accept the call first (if any), then per getter the states it is
/// allowed in, its output argument, its count argument with the model's
/// count it must match, and the instance method that fills the vector.
macro_rules! vector_getters {
    ([$instance:ident: $instance_type:ty] -> $status:ty; [$($check:ident)?];
        $name:ident in $allowed:path, $values:ident, ($count:ident, $expected:ident), $get:ident;
        $($rest:tt)*
    ) => {
        $crate::guarded_macro::guarded! {
            [$instance: $instance_type] -> $status;

            #[doc = concat!("`", stringify!($name), "`.")]
            ///
            /// # Safety
            #[doc = concat!(
                "The instance is NULL or live; `", stringify!($values),
                "` NULL or `", stringify!($count), "` writable."
            )]
            fn $name($values: *mut f64, $count: usize) in $allowed,
                logs format!("{} = {}", stringify!($count), $count),
                |i| {
                    $(i.$check()?;)?
                    $crate::instance::Instance::<M>::check_count(
                        stringify!($count),
                        $count,
                        M::$expected,
                    )?;
                    i.$get($crate::c_args::output_slice($values, $count, stringify!($values))?)
                };
        }
        $crate::guarded_macro::vector_getters!(
            [$instance: $instance_type] -> $status; [$($check)?]; $($rest)*
        );
    };
    ([$instance:ident: $instance_type:ty] -> $status:ty; [$($check:ident)?];) => {};
}

/// Defines the two Model Exchange functions around the master's
/// integrator step, the same in both versions, as [`guarded!`] rows: the
/// header as `guarded!` takes it, the version's Boolean type with its
/// false, and the version's names of set-time and completed-integrator-step.
macro_rules! integrator_step_functions {
    ([$instance:ident: $instance_type:ty] -> $status:ty; $boolean:ty = $false:expr;
        $set_time:ident, $completed:ident;
    ) => {
        $crate::guarded_macro::guarded! {
            [$instance: $instance_type] -> $status;

            #[doc = concat!("`", stringify!($set_time), "`.")]
            ///
            /// # Safety
            /// The instance is NULL or live.
            fn $set_time(time: f64) in $crate::state_machine::SET_TIME,
                logs format!("time = {time}"),
                |i| i.set_time(time);

            #[doc = concat!("`", stringify!($completed), "`: never asks for event mode or to stop.")]
            ///
            /// # Safety
            /// The instance is NULL or live; the two flags NULL or writable.
            fn $completed(
                noSetFMUStatePriorToCurrentPoint: $boolean,
                enterEventMode: *mut $boolean,
                terminateSimulation: *mut $boolean,
            ) in $crate::state_machine::COMPLETED_INTEGRATOR_STEP,
                logs format!("noSetFMUStatePriorToCurrentPoint = {noSetFMUStatePriorToCurrentPoint}"),
                |_| {
                    $crate::c_args::output_slice(enterEventMode, 1, "enterEventMode")?[0] = $false;
                    $crate::c_args::output_slice(terminateSimulation, 1, "terminateSimulation")?[0] =
                        $false;
                    Ok($crate::call_result::Completed::Ok)
                };
        }
    };
}

pub(crate) use {guarded, integrator_step_functions, vector_getters};
