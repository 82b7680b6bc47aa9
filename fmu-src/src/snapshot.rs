//! The FMU state: what fmi2GetFMUstate keeps of an instance, and its serialized form.

use serde::{Deserialize, Serialize};

use crate::identity::{guid_tag, Fnv1a};
use crate::model::Model;
use crate::state::{failed, CallResult, State};
use crate::variables::Store;

/// An instance's state. The field order is the serialized format (postcard writes fields in
/// order): do not reorder.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub(crate) struct Snapshot<M> {
    pub(crate) guid_tag: u64,
    pub(crate) state: State,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
    pub(crate) init_pending: bool,
    pub(crate) outputs_stale: bool,
    pub(crate) store: Store,
    pub(crate) model: M,
}

/// Serialized FMU state: this magic (format version 2), the GUID tag, the payload's length and
/// its FNV-1a checksum (little-endian u64 each), then the payload (postcard).
const SNAPSHOT_MAGIC: &[u8; 8] = b"FMUSRC02";
const SNAPSHOT_HEADER: usize = 32;

impl<M: Model> Snapshot<M> {
    /// Was this state taken of this model (and version)?
    pub(crate) fn is_of_this_model(&self) -> bool {
        self.guid_tag == guid_tag::<M>()
    }

    pub(crate) fn to_bytes(&self) -> CallResult<Vec<u8>> {
        let body =
            postcard::to_stdvec(self).or_else(|e| failed(format!("serializing the state: {e}")))?;
        let mut bytes = Vec::with_capacity(SNAPSHOT_HEADER + body.len());
        bytes.extend_from_slice(SNAPSHOT_MAGIC);
        bytes.extend_from_slice(&guid_tag::<M>().to_le_bytes());
        bytes.extend_from_slice(&(body.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&Fnv1a::of(&body).to_le_bytes());
        bytes.extend_from_slice(&body);
        Ok(bytes)
    }

    /// Reads a serialized state, rejecting anything but an intact state of this model (header,
    /// length, checksum), and validates every value before it can be used.
    /// `f` names the function in messages.
    pub(crate) fn from_bytes(bytes: &[u8], f: &str) -> CallResult<Snapshot<M>> {
        let word = |i: usize| u64::from_le_bytes(bytes[i..i + 8].try_into().expect("8 bytes"));
        if bytes.len() < SNAPSHOT_HEADER || &bytes[..8] != SNAPSHOT_MAGIC {
            return failed(format!(
                "{f}: not a serialized state of this FMU's format (bad header)"
            ));
        }
        if word(8) != guid_tag::<M>() {
            return failed(format!(
                "{f}: the state belongs to another model or version"
            ));
        }
        let body = &bytes[SNAPSHOT_HEADER..];
        if word(16) != body.len() as u64 {
            return failed(format!(
                "{f}: the state is {} bytes long, its header says {} (truncated or with trailing bytes)",
                body.len(),
                word(16)
            ));
        }
        if word(24) != Fnv1a::of(body) {
            return failed(format!(
                "{f}: the state's checksum does not match (corrupted)"
            ));
        }
        let (s, rest): (Snapshot<M>, &[u8]) = postcard::take_from_bytes(body)
            .or_else(|e| failed(format!("{f}: corrupt state: {e}")))?;
        if !rest.is_empty() || !s.is_of_this_model() {
            return failed(format!("{f}: corrupt state"));
        }
        s.validate()
            .or_else(|e| failed(format!("{f}: invalid state: {e}")))?;
        Ok(s)
    }

    /// Every value a state may carry, checked against the model's table and its own rules.
    fn validate(&self) -> Result<(), String> {
        if !matches!(
            self.state,
            State::InitializationMode | State::StepComplete | State::Terminated
        ) {
            return Err(format!(
                "an instance state {:?} cannot be restored",
                self.state
            ));
        }
        let times_ok = self.time.is_finite()
            && self.start_time.is_finite()
            && self.time >= self.start_time
            && self
                .stop_time
                .is_none_or(|t| t.is_finite() && t >= self.start_time);
        if !times_ok {
            return Err(format!(
                "times start {}, now {}, stop {:?}",
                self.start_time, self.time, self.stop_time
            ));
        }
        self.store.validate(M::variables())?;
        self.model.validate_state(&self.store)
    }
}
