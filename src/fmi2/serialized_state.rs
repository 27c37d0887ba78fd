//! The byte form of an FMU state (fmi2SerializeFMUstate): an envelope around
//! the model's own bytes that says what they are, so that a state from another
//! FMU, another format version or a damaged file is refused with a message
//! instead of being read as garbage.
//!
//! Layout (integers little-endian):
//! `MAGIC` (8) · format version u32 · GUID length u32 · GUID (UTF-8) ·
//! interface u8 (0 Model Exchange, 1 Co-Simulation) · instance state u32 ·
//! stop-time flag u8 · stop time f64 · model length u64 · model bytes ·
//! CRC-32 (IEEE) of everything before it, u32. The CRC finds damage, it does not
//! authenticate: every field is also checked for what it may be.

use super::state_machine::State;

pub const MAGIC: &[u8; 8] = b"VFMUSTAT";
/// Raised whenever the layout or a model's byte form changes incompatibly.
pub const FORMAT_VERSION: u32 = 5;

/// What the envelope carries besides the model's bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope<'a> {
    pub guid: &'a str,
    /// Made by a Model Exchange instance (else Co-Simulation).
    pub model_exchange: bool,
    pub state: State,
    pub stop_time: Option<f64>,
    pub model: &'a [u8],
}

pub fn write(e: &Envelope) -> Vec<u8> {
    let mut out = Vec::with_capacity(e.model.len() + e.guid.len() + 48);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(e.guid.len() as u32).to_le_bytes());
    out.extend_from_slice(e.guid.as_bytes());
    out.push(u8::from(!e.model_exchange));
    out.extend_from_slice(&(e.state as u32).to_le_bytes());
    out.push(u8::from(e.stop_time.is_some()));
    out.extend_from_slice(&e.stop_time.unwrap_or(0.0).to_le_bytes());
    out.extend_from_slice(&(e.model.len() as u64).to_le_bytes());
    out.extend_from_slice(e.model);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// A cursor that refuses to read past the end.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| format!("the serialized FMU state ends inside its {what}"))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        Ok(self.take(N, what)?.try_into().expect("N bytes"))
    }
}

/// The instance state of `code`, if an instance of that interface can be in it
/// and a state may be restored into it (never Fatal).
fn state_from(code: u32, model_exchange: bool) -> Option<State> {
    use State::*;
    let legal: &[State] = if model_exchange {
        &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ]
    } else {
        &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
        ]
    };
    legal.iter().copied().find(|s| *s as u32 == code)
}

/// Reads an envelope, checking in order: magic, checksum, version, layout.
/// `expected_guid` and `model_exchange` are the instance's own: a state of another
/// FMU or of the other interface is refused.
pub fn read<'a>(
    bytes: &'a [u8],
    expected_guid: &str,
    model_exchange: bool,
) -> Result<Envelope<'a>, String> {
    if bytes.len() < MAGIC.len() || &bytes[..MAGIC.len()] != MAGIC {
        return Err(
            "these bytes are not a serialized FMU state of this library (no VFMUSTAT header)"
                .into(),
        );
    }
    let (body, crc) = bytes.split_at(bytes.len().saturating_sub(4).max(MAGIC.len()));
    let crc: [u8; 4] = crc
        .try_into()
        .map_err(|_| "the serialized FMU state is truncated".to_string())?;
    if crc32fast::hash(body) != u32::from_le_bytes(crc) {
        return Err(format!(
            "the serialized FMU state is damaged or truncated ({} bytes; its checksum does not match)",
            bytes.len()
        ));
    }
    let mut r = Reader {
        bytes: body,
        at: MAGIC.len(),
    };
    let version = u32::from_le_bytes(r.array("format version")?);
    if version != FORMAT_VERSION {
        return Err(format!(
            "the serialized FMU state has format version {version}; this build reads version {FORMAT_VERSION}"
        ));
    }
    let n = u32::from_le_bytes(r.array("GUID length")?) as usize;
    let guid = std::str::from_utf8(r.take(n, "GUID")?)
        .map_err(|_| "the serialized FMU state's GUID is not UTF-8".to_string())?;
    if guid != expected_guid {
        return Err(format!(
            "the serialized FMU state belongs to the FMU with GUID \"{guid}\", not to this one (\"{expected_guid}\")"
        ));
    }
    let saved_me = match r.array::<1>("interface")?[0] {
        0 => true,
        1 => false,
        other => return Err(format!("the serialized FMU state has no interface {other}")),
    };
    let name = |me: bool| {
        if me {
            "Model Exchange"
        } else {
            "Co-Simulation"
        }
    };
    if saved_me != model_exchange {
        return Err(format!(
            "the serialized FMU state is of a {} instance; this one is {}",
            name(saved_me),
            name(model_exchange)
        ));
    }
    let code = u32::from_le_bytes(r.array("instance state")?);
    let state = state_from(code, model_exchange).ok_or_else(|| {
        format!(
            "the serialized FMU state has instance state {code}, which a {} instance cannot be restored to",
            name(model_exchange)
        )
    })?;
    let has_stop = r.array::<1>("stop time")?[0];
    let stop = f64::from_le_bytes(r.array("stop time")?);
    let stop_time = match has_stop {
        0 => None,
        1 if stop.is_finite() => Some(stop),
        _ => return Err("the serialized FMU state's stop time is invalid".into()),
    };
    let len = u64::from_le_bytes(r.array("model length")?);
    let len = usize::try_from(len).map_err(|_| "the serialized model is too long".to_string())?;
    let model = r.take(len, "model bytes")?;
    if r.at != body.len() {
        return Err(format!(
            "the serialized FMU state has {} bytes after its end",
            body.len() - r.at
        ));
    }
    Ok(Envelope {
        guid,
        model_exchange,
        state,
        stop_time,
        model,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Vec<u8> {
        write(&Envelope {
            guid: "{abc}",
            model_exchange: false,
            state: State::StepComplete,
            stop_time: Some(0.5),
            model: &[1, 2, 3, 4, 5],
        })
    }

    #[test]
    fn what_is_written_reads_back() {
        let b = sample();
        let e = read(&b, "{abc}", false).unwrap();
        assert_eq!(
            (e.state, e.stop_time, e.model),
            (State::StepComplete, Some(0.5), &[1u8, 2, 3, 4, 5][..])
        );
    }

    #[test]
    fn every_damaged_byte_and_every_truncation_is_refused() {
        let b = sample();
        for i in 0..b.len() {
            for flip in [0x01u8, 0x80] {
                let mut c = b.clone();
                c[i] ^= flip;
                assert!(read(&c, "{abc}", false).is_err(), "byte {i} ^ {flip:#x}");
            }
        }
        for n in 0..b.len() {
            assert!(read(&b[..n], "{abc}", false).is_err(), "{n} bytes");
        }
    }

    #[test]
    fn another_fmus_state_and_another_version_are_named() {
        let e = read(&sample(), "{other}", false).unwrap_err();
        assert!(e.contains("{abc}") && e.contains("{other}"), "{e}");
        let mut b = sample();
        b[8..12].copy_from_slice(&7u32.to_le_bytes());
        let n = b.len() - 4;
        let crc = crc32fast::hash(&b[..n]);
        b[n..].copy_from_slice(&crc.to_le_bytes());
        let e = read(&b, "{abc}", false).unwrap_err();
        assert!(e.contains("version 7"), "{e}");
    }

    /// Re-signs `b` after an edit (a crafted state with a valid CRC).
    fn resign(b: &mut [u8]) {
        let n = b.len() - 4;
        let crc = crc32fast::hash(&b[..n]);
        b[n..].copy_from_slice(&crc.to_le_bytes());
    }

    #[test]
    fn the_other_interface_and_unrestorable_states_are_refused_even_when_signed() {
        let e = read(&sample(), "{abc}", true).unwrap_err();
        assert!(
            e.contains("Co-Simulation") && e.contains("Model Exchange"),
            "{e}"
        );
        // The instance state sits after magic, version, GUID length, GUID and interface.
        let at = 8 + 4 + 4 + "{abc}".len() + 1;
        for bad in [State::Fatal, State::EventMode] {
            let mut b = sample();
            b[at..at + 4].copy_from_slice(&(bad as u32).to_le_bytes());
            resign(&mut b);
            assert!(read(&b, "{abc}", false).is_err(), "{bad:?}");
        }
        let me = write(&Envelope {
            guid: "{abc}",
            model_exchange: true,
            state: State::ContinuousTimeMode,
            stop_time: None,
            model: &[],
        });
        assert_eq!(
            read(&me, "{abc}", true).unwrap().state,
            State::ContinuousTimeMode
        );
    }
}
