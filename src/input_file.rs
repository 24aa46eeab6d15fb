//! Reading a file named by a parameter: the one place that checks it before
//! anything is read. A FIFO would block the host forever and `/dev/zero` would be
//! read until memory runs out, so only a regular file is read, and only up to a
//! limit that each kind of file states (far above any real file of its kind).

use std::io::Read;
use std::path::Path;

/// Reads `path`, a regular file of at most `max_bytes`; `what` names the kind of file
/// in the message ("a profile file").
pub fn read_bytes(path: &Path, what: &str, max_bytes: u64) -> Result<Vec<u8>, String> {
    let meta = std::fs::metadata(path).map_err(|e| format!("{}: {e}", path.display()))?;
    if !meta.is_file() {
        let kind = if meta.is_dir() { "a directory" } else { "a device, FIFO or socket" };
        return Err(format!("{}: not a regular file ({kind}); {what} is expected", path.display()));
    }
    if meta.len() > max_bytes {
        return Err(format!("{}: {} bytes, larger than the {max_bytes} bytes that {what} may have", path.display(), meta.len()));
    }
    // The file may grow between the check and the read: read one byte more at most.
    let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(max_bytes + 1).read_to_end(&mut bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    if bytes.len() as u64 > max_bytes {
        return Err(format!("{}: larger than the {max_bytes} bytes that {what} may have", path.display()));
    }
    Ok(bytes)
}

/// As [`read_bytes`], as UTF-8 text.
pub fn read_text(path: &Path, what: &str, max_bytes: u64) -> Result<String, String> {
    String::from_utf8(read_bytes(path, what, max_bytes)?).map_err(|_| format!("{}: not UTF-8 text; {what} is expected", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_regular_files_within_the_limit_are_read() {
        let dir = std::env::temp_dir().join(format!("railfmu-input-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("a.txt");
        std::fs::write(&file, "12345").unwrap();
        assert_eq!(read_text(&file, "a test file", 5).unwrap(), "12345");
        assert!(read_text(&file, "a test file", 4).unwrap_err().contains("larger than the 4 bytes"));
        assert!(read_text(&dir, "a test file", 100).unwrap_err().contains("a directory"));
        assert!(read_bytes(Path::new("/dev/zero"), "a test file", 100).unwrap_err().contains("not a regular file"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
