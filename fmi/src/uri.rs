//! The resource location handed to `fmi2Instantiate`: a `file` URI (RFC 8089).

use std::path::PathBuf;

/// Turns `file:///path`, `file://localhost/path` or `file:/path` (percent-encoded)
/// into a local path. Other schemes and remote hosts are rejected.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri.strip_prefix("file:").ok_or_else(|| format!("resource location '{uri}' is not a file: URI"))?;
    let path = if let Some(authority_and_path) = rest.strip_prefix("//") {
        let (host, path) = match authority_and_path.find('/') {
            Some(i) => authority_and_path.split_at(i),
            None => (authority_and_path, ""),
        };
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!("resource location '{uri}' names a remote host '{host}'"));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location '{uri}' has no absolute path"));
    }
    Ok(PathBuf::from(percent_decode(path)?))
}

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("bad percent-encoding in '{s}'"))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("percent-decoded path '{s}' is not UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn forms_of_file_uris() {
        assert_eq!(file_uri_to_path("file:///tmp/a/resources").unwrap(), PathBuf::from("/tmp/a/resources"));
        assert_eq!(file_uri_to_path("file:/tmp/a/resources/").unwrap(), PathBuf::from("/tmp/a/resources/"));
        assert_eq!(file_uri_to_path("file://localhost/tmp/x").unwrap(), PathBuf::from("/tmp/x"));
        assert_eq!(file_uri_to_path("file:///tmp/my%20fmu/r%C3%A9s").unwrap(), PathBuf::from("/tmp/my fmu/rés"));
        assert!(file_uri_to_path("http://x/y").is_err());
        assert!(file_uri_to_path("file://server/share").is_err());
        assert!(file_uri_to_path("file:///bad%2").is_err());
        assert!(file_uri_to_path("file:relative").is_err());
    }
}
