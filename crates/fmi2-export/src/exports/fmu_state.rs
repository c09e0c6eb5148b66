//! Getting, setting and serializing the FMU state (FMI 2.0 section 2.1.8;
//! `canGetAndSetFMUstate="true"`, `canSerializeFMUstate="true"`). The
//! state logic and the byte format are safe code (`fmu_states`,
//! `crate::snapshot`); here the C pointers are only checked for NULL, read
//! or written. An `fmi2FMUstate` is compared with the instance's own states
//! and never dereferenced.

use crate::c_args::{input_slice, output_slice};
use crate::call_result::Completed;
use crate::error::ArgumentError;
use crate::fmu_states::Handle;
use crate::guard::with_instance;
use crate::model::Fmi2Model;
use crate::state_machine as allowed;
use crate::types::*;

/// Reads `*FMUstate` of an in/out argument.
///
/// # Safety
/// `state` is NULL or points to a readable `fmi2FMUstate`.
unsafe fn read_handle(state: *mut fmi2FMUstate) -> Result<Handle, ArgumentError> {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    let slot = unsafe { output_slice(state, 1, "FMUstate") }?;
    Ok(slot[0] as Handle)
}

/// Writes `handle` to `*FMUstate`.
///
/// # Safety
/// `state` is NULL or points to a writable `fmi2FMUstate`.
unsafe fn write_handle(state: *mut fmi2FMUstate, handle: Handle) -> Result<(), ArgumentError> {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    let slot = unsafe { output_slice(state, 1, "FMUstate") }?;
    slot[0] = handle as fmi2FMUstate;
    Ok(())
}

/// `fmi2GetFMUstate`: saves the instance. A NULL `*FMUstate` gets a new
/// state; a state of this instance is overwritten and returned again.
///
/// # Safety
/// `c` is NULL or a live instance; `FMUstate` NULL or a valid pointer.
pub unsafe fn fmi2GetFMUstate<M: Fmi2Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2GetFMUstate",
            allowed::ANY_STATE,
            String::new,
            |instance| {
                let existing = read_handle(FMUstate)?;
                let handle = instance.get_fmu_state(existing)?;
                write_handle(FMUstate, handle)?;
                Ok(Completed::Ok)
            },
        )
    }
}

/// `fmi2SetFMUstate`: the instance continues from the saved state, bit for
/// bit, in the state-machine state it was saved in.
///
/// # Safety
/// `c` is NULL or a live instance.
pub unsafe fn fmi2SetFMUstate<M: Fmi2Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SetFMUstate",
            allowed::ANY_STATE,
            || format!("FMUstate = {FMUstate:p}"),
            |instance| instance.set_fmu_state(FMUstate as Handle),
        )
    }
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to NULL; a NULL
/// `*FMUstate` is ignored.
///
/// # Safety
/// `c` is NULL or a live instance; `FMUstate` NULL or a valid pointer.
pub unsafe fn fmi2FreeFMUstate<M: Fmi2Model>(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2FreeFMUstate",
            allowed::ANY_STATE,
            String::new,
            |instance| {
                let handle = read_handle(FMUstate)?;
                instance.free_fmu_state(handle)?;
                write_handle(FMUstate, 0)?;
                Ok(Completed::Ok)
            },
        )
    }
}

/// `fmi2SerializedFMUstateSize`: the exact number of bytes of the state.
///
/// # Safety
/// `c` is NULL or a live instance; `size` NULL or writable.
pub unsafe fn fmi2SerializedFMUstateSize<M: Fmi2Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SerializedFMUstateSize",
            allowed::ANY_STATE,
            || format!("FMUstate = {FMUstate:p}"),
            |instance| {
                let bytes = instance.serialize_fmu_state(FMUstate as Handle)?;
                output_slice(size, 1, "size")?[0] = bytes.len();
                Ok(Completed::Ok)
            },
        )
    }
}

/// `fmi2SerializeFMUstate`: writes the state into `serializedState`, whose
/// `size` must be what `fmi2SerializedFMUstateSize` returned.
///
/// # Safety
/// `c` is NULL or a live instance; `serializedState` NULL or `size`
/// writable bytes.
pub unsafe fn fmi2SerializeFMUstate<M: Fmi2Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2SerializeFMUstate",
            allowed::ANY_STATE,
            || format!("FMUstate = {FMUstate:p}, size = {size}"),
            |instance| {
                let bytes = instance.serialize_fmu_state(FMUstate as Handle)?;
                if size != bytes.len() {
                    return Err(ArgumentError::SerializedSizeMismatch {
                        given: size,
                        actual: bytes.len(),
                        size_function: "fmi2SerializedFMUstateSize",
                    }
                    .into());
                }
                let out = output_slice(serializedState.cast::<u8>(), size, "serializedState")?;
                out.copy_from_slice(&bytes);
                Ok(Completed::Ok)
            },
        )
    }
}

/// `fmi2DeSerializeFMUstate`: checks the bytes (format version, GUID,
/// checksum, every value) and makes them a state of this instance, to be
/// applied with `fmi2SetFMUstate`. Bytes from another instance or process
/// of this FMU are accepted; corrupted, truncated or foreign ones are
/// refused with the reason.
///
/// # Safety
/// `c` is NULL or a live instance; `serializedState` NULL or `size`
/// readable bytes; `FMUstate` NULL or a valid pointer.
pub unsafe fn fmi2DeSerializeFMUstate<M: Fmi2Model>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the pointers are what this function's caller guarantees (its # Safety section).
    unsafe {
        with_instance::<M>(
            c,
            "fmi2DeSerializeFMUstate",
            allowed::ANY_STATE,
            || format!("size = {size}"),
            |instance| {
                let bytes = input_slice(serializedState.cast::<u8>(), size, "serializedState")?;
                let existing = read_handle(FMUstate)?;
                let handle = instance.deserialize_fmu_state(bytes, existing)?;
                write_handle(FMUstate, handle)?;
                Ok(Completed::Ok)
            },
        )
    }
}
