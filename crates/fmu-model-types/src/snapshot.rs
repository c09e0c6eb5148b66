//! The byte format of saved simulation states (FMI 2.0 section 2.1.8,
//! "Getting and Setting the Complete FMU State"): an envelope around a body
//! of little-endian fields.
//!
//! ```text
//! magic      8 bytes   which kind of blob (see the users of `seal`)
//! version    u32       the layout version of the body, the writer's own
//! guid       u32 length + UTF-8 bytes: the modelDescription.xml GUID
//! body       u64 length + bytes: fields in a fixed order, f64 as IEEE bits
//! checksum   u64       FNV-1a 64 of every byte before it
//! ```
//!
//! A blob is refused if it is truncated, has trailing bytes, another magic,
//! version or GUID, or a checksum that does not match. Everything here is
//! safe Rust; the FMI boundary only copies bytes in and out.

use std::fmt;
use std::sync::Arc;

/// Why a blob was refused.
#[derive(Debug, Clone, PartialEq)]
pub enum SnapshotError {
    /// The blob ends before a field that must be there.
    Truncated { needed: usize, available: usize },
    /// Another kind of blob, or not a blob at all.
    WrongMagic,
    /// Written by another version of the format.
    WrongVersion { found: u32, expected: u32 },
    /// Written by an FMU with another modelDescription.xml.
    WrongGuid { found: String, expected: String },
    /// The bytes do not add up to their checksum.
    ChecksumMismatch,
    /// Bytes after the checksum.
    TrailingBytes(usize),
    /// The checksum matched but a flag byte is neither 0 nor 1.
    InvalidFlag(u8),
    /// A code (an instance state, an integrator) that names nothing here.
    UnknownCode { field: &'static str, code: u32 },
    /// A number that must be finite is not.
    NotFinite { field: &'static str, value: f64 },
    /// A number that must be finite and positive is not.
    NotPositive { field: &'static str, value: f64 },
    /// An integer variable saved as a number that is not an `i32`.
    NotAnInteger { name: &'static str, value: f64 },
    /// The model refuses what the fields hold: a value its setter would
    /// refuse from a master, or fields that contradict each other. The
    /// model's own error, kept as its type (`source` gives it).
    Refused(ModelRefusal),
}

impl SnapshotError {
    /// The model's refusal of the fields, kept as its type.
    pub fn refused(e: impl std::error::Error + Send + Sync + 'static) -> SnapshotError {
        SnapshotError::Refused(ModelRefusal(Arc::new(e)))
    }
}

/// The model's own error about a saved state's fields.
#[derive(Debug, Clone)]
pub struct ModelRefusal(pub Arc<dyn std::error::Error + Send + Sync>);

/// Refusals compare by what they say: the model's error type need not be
/// comparable.
impl PartialEq for ModelRefusal {
    fn eq(&self, other: &ModelRefusal) -> bool {
        self.0.to_string() == other.0.to_string()
    }
}

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SnapshotError::Truncated { needed, available } => write!(
                f,
                "the serialized state is truncated: {needed} more bytes needed, {available} left"
            ),
            SnapshotError::WrongMagic => {
                write!(f, "the bytes are not a serialized state of this FMU (wrong magic)")
            }
            SnapshotError::WrongVersion { found, expected } => write!(
                f,
                "the serialized state has format version {found}, this FMU reads version {expected}"
            ),
            SnapshotError::WrongGuid { found, expected } => write!(
                f,
                "the serialized state comes from the FMU with GUID {found}, not this one ({expected})"
            ),
            SnapshotError::ChecksumMismatch => {
                write!(f, "the serialized state is corrupted (checksum mismatch)")
            }
            SnapshotError::TrailingBytes(n) => {
                write!(f, "the serialized state has {n} unexpected trailing bytes")
            }
            SnapshotError::InvalidFlag(byte) => write!(
                f,
                "the serialized state holds an invalid value: a flag is {byte}, not 0 or 1"
            ),
            SnapshotError::UnknownCode { field, code } => write!(
                f,
                "the serialized state holds an invalid value: {field} code {code} names nothing"
            ),
            SnapshotError::NotFinite { field, value } => write!(
                f,
                "the serialized state holds an invalid value: {field} is {value}"
            ),
            SnapshotError::NotPositive { field, value } => write!(
                f,
                "the serialized state holds an invalid value: {field} is {value}, not a positive number"
            ),
            SnapshotError::NotAnInteger { name, value } => write!(
                f,
                "the serialized state holds an invalid value: {name} = {value} is not an integer"
            ),
            SnapshotError::Refused(ModelRefusal(e)) => {
                write!(f, "the serialized state holds an invalid value: {e}")
            }
        }
    }
}

impl std::error::Error for SnapshotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SnapshotError::Refused(ModelRefusal(e)) => Some(e.as_ref()),
            _ => None,
        }
    }
}

/// FNV-1a, 64 bit (Fowler, Noll, Vo): offset basis and prime of the
/// published parameters.
pub fn fnv1a_64(bytes: &[u8]) -> u64 {
    const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    bytes.iter().fold(OFFSET_BASIS, |hash, &b| {
        (hash ^ u64::from(b)).wrapping_mul(PRIME)
    })
}

/// Appends fields to a body.
#[derive(Debug, Default)]
pub struct Writer {
    bytes: Vec<u8>,
}

impl Writer {
    pub fn new() -> Self {
        Writer::default()
    }

    pub fn u8(&mut self, value: u8) {
        self.bytes.push(value);
    }

    pub fn bool(&mut self, value: bool) {
        self.u8(value as u8);
    }

    pub fn u32(&mut self, value: u32) {
        self.bytes.extend_from_slice(&value.to_le_bytes());
    }

    pub fn u64(&mut self, value: u64) {
        self.bytes.extend_from_slice(&value.to_le_bytes());
    }

    /// The IEEE 754 bits, so that every value (NaN payloads included)
    /// comes back identical.
    pub fn f64(&mut self, value: f64) {
        self.u64(value.to_bits());
    }

    pub fn f64s(&mut self, values: &[f64]) {
        for &v in values {
            self.f64(v);
        }
    }

    fn raw(&mut self, bytes: &[u8]) {
        self.bytes.extend_from_slice(bytes);
    }

    /// The body written so far.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
}

/// Reads fields of a body in the order they were written.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        if self.bytes.len() < n {
            return Err(SnapshotError::Truncated {
                needed: n,
                available: self.bytes.len(),
            });
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], SnapshotError> {
        let mut out = [0; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }

    pub fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.take(1)?[0])
    }

    pub fn bool(&mut self) -> Result<bool, SnapshotError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(SnapshotError::InvalidFlag(other)),
        }
    }

    pub fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    pub fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(self.array()?))
    }

    pub fn f64(&mut self) -> Result<f64, SnapshotError> {
        Ok(f64::from_bits(self.u64()?))
    }

    pub fn f64s<const N: usize>(&mut self) -> Result<[f64; N], SnapshotError> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.f64()?;
        }
        Ok(out)
    }

    /// Fails unless every byte was read.
    pub fn finish(self) -> Result<(), SnapshotError> {
        match self.bytes.len() {
            0 => Ok(()),
            n => Err(SnapshotError::TrailingBytes(n)),
        }
    }
}

/// Wraps `body` in the envelope: magic, version, GUID, length, checksum.
/// `version` is the layout version of `body`; whoever writes the body
/// raises it whenever a field is added, removed or reordered.
pub fn seal(magic: &[u8; 8], version: u32, guid: &str, body: &[u8]) -> Vec<u8> {
    let mut w = Writer::new();
    w.raw(magic);
    w.u32(version);
    w.u32(guid.len() as u32);
    w.raw(guid.as_bytes());
    w.u64(body.len() as u64);
    w.raw(body);
    let checksum = fnv1a_64(&w.bytes);
    w.u64(checksum);
    w.into_bytes()
}

/// Checks the envelope of `blob` and returns a reader of its body.
/// The checksum is verified before any field is trusted.
pub fn open<'a>(
    magic: &[u8; 8],
    expected_version: u32,
    expected_guid: &str,
    blob: &'a [u8],
) -> Result<Reader<'a>, SnapshotError> {
    const CHECKSUM_SIZE: usize = 8;
    let mut header = Reader::new(blob);
    if header.take(magic.len())? != magic {
        return Err(SnapshotError::WrongMagic);
    }
    let version = header.u32()?;
    let guid_length = header.u32()? as usize;
    let guid = header.take(guid_length)?;
    let body_length = header.u64()?;
    let body_length = usize::try_from(body_length).map_err(|_| SnapshotError::Truncated {
        needed: usize::MAX,
        available: header.bytes.len(),
    })?;
    let body = header.take(body_length)?;
    let checked_length = blob.len() - header.bytes.len();
    let checksum = header.u64()?;
    if !header.bytes.is_empty() {
        return Err(SnapshotError::TrailingBytes(header.bytes.len()));
    }
    debug_assert_eq!(checked_length + CHECKSUM_SIZE, blob.len());
    if fnv1a_64(&blob[..checked_length]) != checksum {
        return Err(SnapshotError::ChecksumMismatch);
    }
    if version != expected_version {
        return Err(SnapshotError::WrongVersion {
            found: version,
            expected: expected_version,
        });
    }
    if guid != expected_guid.as_bytes() {
        return Err(SnapshotError::WrongGuid {
            found: String::from_utf8_lossy(guid).into_owned(),
            expected: expected_guid.to_string(),
        });
    }
    Ok(Reader::new(body))
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAGIC: &[u8; 8] = b"TESTBLOB";
    const FORMAT_VERSION: u32 = 3;

    fn sample() -> Vec<u8> {
        let mut w = Writer::new();
        w.f64(-0.0);
        w.f64(f64::from_bits(0x7ff8_0000_0000_1234));
        w.u64(u64::MAX);
        w.bool(true);
        seal(MAGIC, FORMAT_VERSION, "{guid}", &w.into_bytes())
    }

    #[test]
    fn fnv1a_matches_the_published_test_vectors() {
        assert_eq!(fnv1a_64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a_64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a_64(b"foobar"), 0x8594_4171_f739_67e8);
    }

    #[test]
    fn fields_come_back_bit_for_bit() {
        let blob = sample();
        let mut r = open(MAGIC, FORMAT_VERSION, "{guid}", &blob).unwrap();
        assert_eq!(r.f64().unwrap().to_bits(), (-0.0f64).to_bits());
        assert_eq!(r.f64().unwrap().to_bits(), 0x7ff8_0000_0000_1234);
        assert_eq!(r.u64().unwrap(), u64::MAX);
        assert!(r.bool().unwrap());
        r.finish().unwrap();
    }

    #[test]
    fn every_single_bit_flip_and_every_truncation_is_refused() {
        let blob = sample();
        for i in 0..blob.len() {
            for bit in 0..8 {
                let mut bad = blob.clone();
                bad[i] ^= 1 << bit;
                assert!(
                    open(MAGIC, FORMAT_VERSION, "{guid}", &bad).is_err(),
                    "byte {i} bit {bit}"
                );
            }
        }
        for n in 0..blob.len() {
            assert!(
                open(MAGIC, FORMAT_VERSION, "{guid}", &blob[..n]).is_err(),
                "length {n}"
            );
        }
        let mut longer = blob.clone();
        longer.push(0);
        assert_eq!(
            open(MAGIC, FORMAT_VERSION, "{guid}", &longer).unwrap_err(),
            SnapshotError::TrailingBytes(1)
        );
    }

    #[test]
    fn foreign_blobs_are_refused_with_the_reason() {
        let blob = sample();
        assert!(matches!(
            open(MAGIC, FORMAT_VERSION, "{other}", &blob),
            Err(SnapshotError::WrongGuid { .. })
        ));
        assert_eq!(
            open(b"OTHERKND", FORMAT_VERSION, "{guid}", &blob).unwrap_err(),
            SnapshotError::WrongMagic
        );
        // A well-formed blob of a future version, checksum and all.
        let mut future = blob.clone();
        future[8..12].copy_from_slice(&(FORMAT_VERSION + 1).to_le_bytes());
        let n = future.len() - 8;
        let checksum = fnv1a_64(&future[..n]);
        future[n..].copy_from_slice(&checksum.to_le_bytes());
        assert_eq!(
            open(MAGIC, FORMAT_VERSION, "{guid}", &future).unwrap_err(),
            SnapshotError::WrongVersion {
                found: FORMAT_VERSION + 1,
                expected: FORMAT_VERSION
            }
        );
    }
}
