//! NumPy's `.npy` format (version 1.0) for `rotorlab simulate --format npy`: one structured
//! array with a little-endian float64 field per channel, so `numpy.load("run.npy")["pitch"]`
//! is a channel. The rows are the raw bytes of the samples: writing costs a copy, not a float
//! formatting per value.
//!
//! Layout: the magic `\x93NUMPY`, version 1.0, the header length (u16, little-endian), the
//! header (a Python dict literal, padded with spaces and ended by `\n` so that the data starts
//! on a 64-byte boundary), then the rows.

use std::io::{Seek, SeekFrom, Write};

/// Room reserved in the header's shape for the row count, in digits, so that the header can be
/// rewritten in place with the final count when a run stops early.
const COUNT_DIGITS: usize = 20;

/// The header bytes (magic to `\n`) for `rows` rows of the channels `names`.
pub fn header(names: &[String], rows: u64) -> Result<Vec<u8>, String> {
    let mut fields = Vec::with_capacity(names.len());
    for n in names {
        if n.is_empty() || !n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
            return Err(format!(
                "channel `{n}` cannot be an .npy field name (letters, digits and _ only): use --format csv"
            ));
        }
        fields.push(format!("('{n}', '<f8')"));
    }
    let count = format!("{rows:<COUNT_DIGITS$}");
    let dict = format!(
        "{{'descr': [{}], 'fortran_order': False, 'shape': ({},), }}",
        fields.join(", "),
        count.trim_end()
    );
    // Pad so that magic (6) + version (2) + length (2) + dict + padding + '\n' is a multiple
    // of 64, keeping the room for a longer count.
    let room = COUNT_DIGITS - count.trim_end().len();
    let unpadded = 10 + dict.len() + room + 1;
    let pad = room + (64 - unpadded % 64) % 64;
    let text_len = dict.len() + pad + 1;
    let len = u16::try_from(text_len).map_err(|_| {
        format!(
            "{} channels make an .npy header over 64 KiB: use --format csv",
            names.len()
        )
    })?;
    let mut out = Vec::with_capacity(10 + text_len);
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&len.to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    out.extend(std::iter::repeat_n(b' ', pad));
    out.push(b'\n');
    Ok(out)
}

/// One row's bytes: the samples as little-endian float64, appended to `line`.
pub fn row(values: &[f64], line: &mut Vec<u8>) {
    for v in values {
        line.extend_from_slice(&v.to_le_bytes());
    }
}

/// Rewrites the header of an .npy file written for `planned` rows with the `actual` count (a run
/// that stopped early); the header keeps its length.
pub fn fix_count<F: Write + Seek>(
    file: &mut F,
    names: &[String],
    planned: u64,
    actual: u64,
) -> Result<(), String> {
    let old = header(names, planned)?;
    let new = header(names, actual)?;
    debug_assert_eq!(old.len(), new.len());
    file.seek(SeekFrom::Start(0))
        .and_then(|_| file.write_all(&new))
        .and_then(|_| file.flush())
        .map_err(|e| format!("rewriting the .npy header: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_is_aligned_and_keeps_its_length_for_any_count() {
        let names: Vec<String> = ["time", "pitch", "rotor_1_speed"]
            .map(String::from)
            .to_vec();
        let a = header(&names, 12).unwrap();
        let b = header(&names, 123_456_789_012).unwrap();
        assert_eq!(a.len() % 64, 0);
        assert_eq!(a.len(), b.len());
        assert_eq!(&a[..8], b"\x93NUMPY\x01\x00");
        let len = u16::from_le_bytes([a[8], a[9]]) as usize;
        assert_eq!(len + 10, a.len());
        let text = std::str::from_utf8(&a[10..]).unwrap();
        assert!(text.starts_with(
            "{'descr': [('time', '<f8'), ('pitch', '<f8'), ('rotor_1_speed', '<f8')], 'fortran_order': False, 'shape': (12,), }"
        ), "{text}");
        assert!(text.ends_with('\n'));
        assert!(header(&["a b".to_string()], 1).is_err());
    }
}
