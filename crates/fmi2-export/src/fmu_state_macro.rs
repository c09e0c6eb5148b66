//! [`fmu_state_functions!`]: getting, setting and serializing the FMU
//! state, written once for both versions (FMI 2.0 section 2.1.8, FMI 3.0
//! section 2.3.6). The state logic and the byte format are safe code
//! (`fmu_states`, `crate::snapshot`); here the C pointers are only checked
//! for NULL, read or written. A state handle is compared with the
//! instance's own states and never dereferenced.

use std::ffi::c_void;

use crate::c_args::output_slice;
use crate::error::ArgumentError;
use crate::fmu_states::Handle;

/// Reads `*state` of an in/out argument named `argument`.
///
/// # Safety
/// `state` is NULL or points to a readable state handle.
pub(crate) unsafe fn read_handle(
    state: *mut *mut c_void,
    argument: &'static str,
) -> Result<Handle, ArgumentError> {
    // SAFETY: the caller's guarantee.
    let slot = unsafe { output_slice(state, 1, argument) }?;
    Ok(slot[0] as Handle)
}

/// Writes `handle` to `*state`, the argument named `argument`.
///
/// # Safety
/// `state` is NULL or points to a writable state handle.
pub(crate) unsafe fn write_handle(
    state: *mut *mut c_void,
    argument: &'static str,
    handle: Handle,
) -> Result<(), ArgumentError> {
    // SAFETY: the caller's guarantee.
    let slot = unsafe { output_slice(state, 1, argument) }?;
    slot[0] = handle as *mut c_void;
    Ok(())
}

/// Defines the six FMU-state functions of a version as
/// [`guarded!`](crate::guarded_macro::guarded) rows: the header as
/// `guarded!` takes it, the name of the state argument with its type and
/// the byte type of the serialized state, then the version's names of
/// get, set, free, serialized size, serialize and deserialize.
macro_rules! fmu_state_functions {
    ([$instance:ident: $instance_type:ty] -> $status:ty;
        $state:ident: $state_type:ty, $byte:ty;
        $get:ident, $set:ident, $free:ident, $size:ident, $serialize:ident, $deserialize:ident;
    ) => {
        $crate::guarded_macro::guarded! {
            [$instance: $instance_type] -> $status;

            #[doc = concat!("`", stringify!($get), "`: saves the instance. A NULL `*", stringify!($state), "`")]
            /// gets a new state; a state of this instance is overwritten
            /// and returned again.
            ///
            /// # Safety
            /// The instance is NULL or live; the state argument NULL or a
            /// valid pointer.
            fn $get($state: *mut $state_type) in $crate::state_machine::ANY_STATE,
                |i| {
                    let existing = $crate::fmu_state_macro::read_handle($state, stringify!($state))?;
                    let handle = i.get_fmu_state(existing)?;
                    $crate::fmu_state_macro::write_handle($state, stringify!($state), handle)?;
                    Ok($crate::call_result::Completed::Ok)
                };

            #[doc = concat!("`", stringify!($set), "`: the instance continues from the saved state,")]
            /// bit for bit, in the state-machine state it was saved in.
            ///
            /// # Safety
            /// The instance is NULL or live.
            fn $set($state: $state_type) in $crate::state_machine::ANY_STATE,
                logs format!("{} = {:p}", stringify!($state), $state),
                |i| i.set_fmu_state($state as $crate::fmu_states::Handle);

            #[doc = concat!("`", stringify!($free), "`: frees `*", stringify!($state), "` and sets it to NULL;")]
            /// a NULL state is ignored.
            ///
            /// # Safety
            /// The instance is NULL or live; the state argument NULL or a
            /// valid pointer.
            fn $free($state: *mut $state_type) in $crate::state_machine::ANY_STATE,
                |i| {
                    let handle = $crate::fmu_state_macro::read_handle($state, stringify!($state))?;
                    i.free_fmu_state(handle)?;
                    $crate::fmu_state_macro::write_handle($state, stringify!($state), 0)?;
                    Ok($crate::call_result::Completed::Ok)
                };

            #[doc = concat!("`", stringify!($size), "`: the exact number of bytes of the state.")]
            ///
            /// # Safety
            /// The instance is NULL or live; `size` NULL or writable.
            fn $size($state: $state_type, size: *mut usize) in $crate::state_machine::ANY_STATE,
                logs format!("{} = {:p}", stringify!($state), $state),
                |i| {
                    let bytes = i.serialize_fmu_state($state as $crate::fmu_states::Handle)?;
                    $crate::c_args::output_slice(size, 1, "size")?[0] = bytes.len();
                    Ok($crate::call_result::Completed::Ok)
                };

            #[doc = concat!("`", stringify!($serialize), "`: writes the state into `serializedState`,")]
            #[doc = concat!("whose `size` must be what `", stringify!($size), "` returned.")]
            ///
            /// # Safety
            /// The instance is NULL or live; `serializedState` NULL or
            /// `size` writable bytes.
            fn $serialize($state: $state_type, serializedState: *mut $byte, size: usize)
                in $crate::state_machine::ANY_STATE,
                logs format!("{} = {:p}, size = {size}", stringify!($state), $state),
                |i| {
                    let bytes = i.serialize_fmu_state($state as $crate::fmu_states::Handle)?;
                    if size != bytes.len() {
                        return Err($crate::error::ArgumentError::SerializedSizeMismatch {
                            given: size,
                            actual: bytes.len(),
                            size_function: stringify!($size),
                        }
                        .into());
                    }
                    let out = $crate::c_args::output_slice(
                        serializedState.cast::<u8>(),
                        size,
                        "serializedState",
                    )?;
                    out.copy_from_slice(&bytes);
                    Ok($crate::call_result::Completed::Ok)
                };

            #[doc = concat!("`", stringify!($deserialize), "`: checks the bytes (format version, model,")]
            /// checksum, every value) and makes them a state of this
            /// instance. Bytes from another instance or process of this FMU
            /// are accepted; corrupted, truncated or foreign ones are
            /// refused with the reason.
            ///
            /// # Safety
            /// The instance is NULL or live; `serializedState` NULL or
            /// `size` readable bytes; the state argument NULL or a valid
            /// pointer.
            fn $deserialize(serializedState: *const $byte, size: usize, $state: *mut $state_type)
                in $crate::state_machine::ANY_STATE,
                logs format!("size = {size}"),
                |i| {
                    let bytes = $crate::c_args::input_slice(
                        serializedState.cast::<u8>(),
                        size,
                        "serializedState",
                    )?;
                    let existing = $crate::fmu_state_macro::read_handle($state, stringify!($state))?;
                    let handle = i.deserialize_fmu_state(bytes, existing)?;
                    $crate::fmu_state_macro::write_handle($state, stringify!($state), handle)?;
                    Ok($crate::call_result::Completed::Ok)
                };
        }
    };
}

pub(crate) use fmu_state_functions;
