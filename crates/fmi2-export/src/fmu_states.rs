//! FMU states (FMI 2.0 section 2.1.8): what `fmi2GetFMUstate` saves, and
//! the states an instance has handed out.
//!
//! A saved state is the model plus the instance fields that decide what
//! the next calls do: the state-machine state, start and stop time, and
//! whether the initialization outputs are stale. The logger and the
//! debug-logging settings are the master's and are not part of it.
//!
//! The master receives an `fmi2FMUstate` that is the address of a state
//! the instance owns. The instance only ever compares such handles with
//! the addresses of its own states, never dereferences what the master
//! passes, so a stale, foreign or garbage handle is an error, not a crash.
//! The consequence: a state belongs to the instance that made it; to move
//! a state to another instance or process, serialize it.

use crate::error::ArgumentError;
use crate::model::Fmi2Model;
use crate::snapshot::{self, Reader, SnapshotError, Writer};
use crate::state_machine::FmiState;

/// One saved instance.
#[derive(Debug, Clone)]
pub struct SavedInstance<M> {
    pub model: M,
    pub fmi_state: FmiState,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub initialization_outdated: bool,
}

impl<M: Fmi2Model> SavedInstance<M> {
    /// The state as bytes: envelope of [`crate::snapshot`] with the model's
    /// magic, layout version and GUID; body = the instance fields, then the
    /// model's fields.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.u8(self.fmi_state.code());
        w.f64(self.start_time);
        w.bool(self.stop_time.is_some());
        w.f64(self.stop_time.unwrap_or(0.0));
        w.bool(self.initialization_outdated);
        self.model.write_state(&mut w);
        snapshot::seal(M::STATE_MAGIC, M::STATE_VERSION, M::GUID, &w.into_bytes())
    }

    /// Reads [`SavedInstance::to_bytes`], refusing corrupted, truncated or
    /// foreign bytes.
    pub fn from_bytes(bytes: &[u8]) -> Result<SavedInstance<M>, SnapshotError> {
        let mut r = snapshot::open(M::STATE_MAGIC, M::STATE_VERSION, M::GUID, bytes)?;
        let saved = SavedInstance::read_body(&mut r)?;
        r.finish()?;
        Ok(saved)
    }

    fn read_body(r: &mut Reader) -> Result<SavedInstance<M>, SnapshotError> {
        let code = r.u8()?;
        let fmi_state = FmiState::from_code(code).ok_or(SnapshotError::UnknownCode {
            field: "instance state",
            code: u32::from(code),
        })?;
        let start_time = r.f64()?;
        let has_stop_time = r.bool()?;
        let stop_time = r.f64()?;
        let initialization_outdated = r.bool()?;
        if !start_time.is_finite() {
            return Err(SnapshotError::NotFinite {
                field: "the start time",
                value: start_time,
            });
        }
        if has_stop_time && !stop_time.is_finite() {
            return Err(SnapshotError::NotFinite {
                field: "the stop time",
                value: stop_time,
            });
        }
        Ok(SavedInstance {
            model: M::read_state(r)?,
            fmi_state,
            start_time,
            stop_time: has_stop_time.then_some(stop_time),
            initialization_outdated,
        })
    }
}

/// An `fmi2FMUstate` as a number: 0 is NULL.
pub type Handle = usize;

/// The states one instance has handed out and not yet freed.
#[derive(Debug)]
pub struct FmuStates<M> {
    // Boxed: a state's address is its handle and must not move when the
    // vector grows, which is what clippy's `vec_box` does not know.
    #[allow(clippy::vec_box)]
    owned: Vec<Box<SavedInstance<M>>>,
}

impl<M> Default for FmuStates<M> {
    fn default() -> Self {
        FmuStates { owned: Vec::new() }
    }
}

impl<M> FmuStates<M> {
    fn handle_of(saved: &SavedInstance<M>) -> Handle {
        saved as *const SavedInstance<M> as Handle
    }

    fn position(&self, handle: Handle) -> Option<usize> {
        self.owned.iter().position(|s| Self::handle_of(s) == handle)
    }

    /// Stores `saved` in the state `handle` if that is one of ours, or in
    /// a new one if `handle` is 0 (FMI 2.0 section 2.1.8: a non-NULL
    /// `*FMUstate` is reused). Returns the handle.
    pub fn store(
        &mut self,
        handle: Handle,
        saved: SavedInstance<M>,
    ) -> Result<Handle, ArgumentError> {
        if handle == 0 {
            let boxed = Box::new(saved);
            let handle = Self::handle_of(&boxed);
            self.owned.push(boxed);
            return Ok(handle);
        }
        let i = self.position(handle).ok_or_else(|| unknown(handle))?;
        *self.owned[i] = saved;
        Ok(handle)
    }

    /// The state behind `handle`.
    pub fn get(&self, handle: Handle) -> Result<&SavedInstance<M>, ArgumentError> {
        if handle == 0 {
            return Err(ArgumentError::NullFmuState);
        }
        self.position(handle)
            .map(|i| &*self.owned[i])
            .ok_or_else(|| unknown(handle))
    }

    /// Frees the state behind `handle`; 0 is ignored (section 2.1.8).
    pub fn free(&mut self, handle: Handle) -> Result<(), ArgumentError> {
        if handle == 0 {
            return Ok(());
        }
        let i = self.position(handle).ok_or_else(|| unknown(handle))?;
        self.owned.swap_remove(i);
        Ok(())
    }

    /// How many states are outstanding.
    pub fn len(&self) -> usize {
        self.owned.len()
    }

    pub fn is_empty(&self) -> bool {
        self.owned.is_empty()
    }
}

fn unknown(handle: Handle) -> ArgumentError {
    ArgumentError::UnknownFmuState(handle)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_model::Counter;

    fn saved(time: f64) -> SavedInstance<Counter> {
        SavedInstance {
            model: Counter::at(time),
            fmi_state: FmiState::StepComplete,
            start_time: time,
            stop_time: Some(2.0),
            initialization_outdated: false,
        }
    }

    #[test]
    fn handles_are_stable_reused_and_freed() {
        let mut states = FmuStates::default();
        let a = states.store(0, saved(0.0)).unwrap();
        let b = states.store(0, saved(1.0)).unwrap();
        assert_ne!(a, b);
        assert_eq!(states.store(a, saved(0.5)).unwrap(), a);
        assert_eq!(states.get(a).unwrap().start_time, 0.5);
        assert_eq!(states.get(b).unwrap().start_time, 1.0);
        states.free(a).unwrap();
        let e = states.get(a).unwrap_err();
        assert_eq!(e, ArgumentError::UnknownFmuState(a));
        assert!(
            e.to_string().contains("not a state of this instance"),
            "{e}"
        );
        assert!(states.free(a).is_err());
        states.free(0).unwrap();
        assert_eq!(states.len(), 1);
        assert!(states.store(12345, saved(0.0)).is_err());
    }

    #[test]
    fn bytes_round_trip_and_refuse_corruption() {
        let original = saved(0.25);
        let bytes = original.to_bytes();
        let back = SavedInstance::<Counter>::from_bytes(&bytes).unwrap();
        assert_eq!(back.to_bytes(), bytes);
        assert_eq!(back.fmi_state, FmiState::StepComplete);
        assert_eq!(back.stop_time, Some(2.0));
        assert_eq!(back.model, original.model);
        let mut bad = bytes.clone();
        let middle = bad.len() / 2;
        bad[middle] ^= 1;
        assert_eq!(
            SavedInstance::<Counter>::from_bytes(&bad).unwrap_err(),
            SnapshotError::ChecksumMismatch
        );
        // Another kind of blob of the same model is not an FMU state.
        let other = snapshot::seal(b"OTHERKND", Counter::STATE_VERSION, Counter::GUID, &[]);
        assert_eq!(
            SavedInstance::<Counter>::from_bytes(&other).unwrap_err(),
            SnapshotError::WrongMagic
        );
    }
}
