//! Decoding of `fmuResourceLocation` (FMI 2.0 §2.1.5): a `file:` URI (RFC 8089) of the
//! FMU's `resources` directory.

use std::ffi::OsString;
use std::os::unix::ffi::OsStringExt;
use std::path::PathBuf;

/// `file:///abs`, `file:/abs` and `file://localhost/abs` → `/abs`, with percent-escapes
/// decoded. Other hosts (UNC paths) and other schemes are refused.
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .get(..5)
        .filter(|scheme| scheme.eq_ignore_ascii_case("file:"))
        .and_then(|_| uri.get(5..))
        .ok_or_else(|| format!("\"{uri}\" is not a file: URI"))?;
    let path = if let Some(authority_and_path) = rest.strip_prefix("//") {
        let (authority, path) = match authority_and_path.find('/') {
            Some(slash) => (
                authority_and_path.get(..slash).unwrap_or(""),
                authority_and_path.get(slash..).unwrap_or(""),
            ),
            None => (authority_and_path, ""),
        };
        if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
            return Err(format!("\"{uri}\" names the remote host \"{authority}\""));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("\"{uri}\" has no absolute path"));
    }
    // A query or fragment is not part of the path.
    let path = path.split(['?', '#']).next().unwrap_or("");
    Ok(PathBuf::from(OsString::from_vec(percent_decode(path)?)))
}

fn percent_decode(text: &str) -> Result<Vec<u8>, String> {
    let bytes = text.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut position = 0;
    while let Some(&byte) = bytes.get(position) {
        if byte == b'%' {
            let hex = bytes
                .get(position + 1..position + 3)
                .and_then(|pair| std::str::from_utf8(pair).ok())
                .and_then(|pair| u8::from_str_radix(pair, 16).ok())
                .ok_or_else(|| format!("bad percent-escape in \"{text}\""))?;
            decoded.push(hex);
            position += 3;
        } else {
            decoded.push(byte);
            position += 1;
        }
    }
    Ok(decoded)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_the_usual_forms() {
        for uri in [
            "file:///tmp/a%20b/resources",
            "file:/tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources",
            "FILE:///tmp/a b/resources",
        ] {
            assert_eq!(
                file_uri_to_path(uri),
                Ok(PathBuf::from("/tmp/a b/resources")),
                "{uri}"
            );
        }
        assert_eq!(file_uri_to_path("file:///"), Ok(PathBuf::from("/")));
        assert_eq!(
            file_uri_to_path("file:///x/%C3%A9/"),
            Ok(PathBuf::from("/x/é/"))
        );
    }

    #[test]
    fn refuses_what_is_no_local_file() {
        for uri in [
            "http://x/y",
            "file://server/share",
            "file:relative",
            "file:///bad%2",
            "file:///bad%zz",
            "",
            "fil",
        ] {
            assert!(file_uri_to_path(uri).is_err(), "{uri}");
        }
    }
}
