//! The modelDescription `guid`: a deterministic fingerprint of the XML
//! content, so that any change to the variables, units or capabilities gives
//! a new GUID (FMI 2.0 section 2.2.1: the guid is a fingerprint of the
//! model description; section 2.1.5: `fmi2Instantiate` checks that the
//! master passes this one) while rebuilding the same content gives the same
//! one.

/// 128-bit FNV-1a (http://www.isthe.com/chongo/tech/comp/fnv/): small, no
/// dependency, and more than enough to tell two model descriptions apart.
/// It is not used for anything security-related.
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET_BASIS: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    bytes.iter().fold(OFFSET_BASIS, |hash, &b| {
        (hash ^ u128::from(b)).wrapping_mul(PRIME)
    })
}

/// The hash in the usual GUID spelling `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid_of(content: &str) -> String {
    let h = format!("{:032x}", fnv1a_128(content.as_bytes()));
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// A document that names its own fingerprint: rendered once with an empty
/// id to hash, then with that hash. Returns (document, id).
pub fn self_identified(render: impl Fn(&str) -> String) -> (String, String) {
    let id = guid_of(&render(""));
    (render(&id), id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_128_matches_the_published_parameters() {
        // The empty input hashes to the offset basis.
        assert_eq!(fnv1a_128(b""), 0x6c62272e07bb014262b821756295c58d);
        assert_ne!(fnv1a_128(b"a"), fnv1a_128(b"b"));
    }

    #[test]
    fn a_guid_is_spelled_as_usual_and_follows_the_content() {
        let guid = guid_of("<fmiModelDescription/>");
        assert_eq!(guid.len(), 38);
        assert!(guid.starts_with('{') && guid.ends_with('}'));
        assert_eq!(guid.matches('-').count(), 4);
        assert_eq!(guid, guid_of("<fmiModelDescription/>"));
        assert_ne!(guid, guid_of("<fmiModelDescription />"));
    }
}
