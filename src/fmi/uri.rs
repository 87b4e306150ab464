//! Decoding of `fmuResourceLocation` (FMI 2.0 §2.1.5): a `file:` URI (RFC 8089) of the
//! FMU's `resources` directory, turned into a path of the platform the binary runs on.
//!
//! The two platforms read the same URI differently (RFC 8089 appendix E), so both rules are
//! written here and each is tested on every host:
//! - POSIX: `file:///abs`, `file:/abs`, `file://localhost/abs` → `/abs`; any other host is a
//!   remote file system the binary cannot open, and is refused.
//! - Windows: `file:///C:/dir`, `file:/C:/dir`, `file://localhost/C:/dir`, `file:C:/dir` (and
//!   the old `C|` form) → `C:\dir`; `file://server/share/dir` and `file:////server/share/dir`
//!   → the UNC path `\\server\share\dir`; a path without a drive is rooted on the current drive.
//!
//! Percent-escapes (`%20` for a space) are decoded after the query and fragment are cut off;
//! an escaped NUL is refused on both platforms, and on Windows so is text that is not UTF-8
//! once decoded (Windows paths are Unicode).

use std::path::PathBuf;

/// Which platform's rules turn the URI into a path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathRules {
    Posix,
    Windows,
}

impl PathRules {
    /// The rules of the platform this binary was built for.
    pub const HOST: PathRules = if cfg!(windows) {
        PathRules::Windows
    } else {
        PathRules::Posix
    };
}

/// The host's path of a `file:` URI (see the module documentation for the accepted forms).
pub fn file_uri_to_path(uri: &str) -> Result<PathBuf, String> {
    let decoded = file_uri_to_native(uri, PathRules::HOST)?;
    Ok(PathBuf::from(native_os_string(decoded, uri)?))
}

/// The path of a `file:` URI under `rules`, as the bytes of the native path (UTF-8 on
/// Windows; on POSIX any bytes but NUL).
pub fn file_uri_to_native(uri: &str, rules: PathRules) -> Result<Vec<u8>, String> {
    let rest = uri
        .get(..5)
        .filter(|scheme| scheme.eq_ignore_ascii_case("file:"))
        .and_then(|_| uri.get(5..))
        .ok_or_else(|| format!("\"{uri}\" is not a file: URI"))?;
    // A query or fragment is not part of the path (cut before decoding: `%23` is a `#`).
    let rest = rest.split(['?', '#']).next().unwrap_or("");
    let (host, path) = match rest.strip_prefix("//") {
        Some(authority_and_path) => {
            let slash = authority_and_path
                .find('/')
                .unwrap_or(authority_and_path.len());
            let (authority, path) = authority_and_path.split_at(slash);
            if authority.is_empty() || authority.eq_ignore_ascii_case("localhost") {
                (None, path)
            } else {
                (Some(authority), path)
            }
        }
        None => (None, rest),
    };
    match rules {
        PathRules::Posix => {
            if let Some(host) = host {
                return Err(format!(
                    "\"{uri}\" names the remote host \"{host}\": only local files can be \
                     opened (file:///path or file://localhost/path)"
                ));
            }
            if !path.starts_with('/') {
                return Err(format!("\"{uri}\" has no absolute path"));
            }
            let decoded = percent_decode(path)?;
            refuse_nul(&decoded, uri)?;
            Ok(decoded)
        }
        PathRules::Windows => windows_path(uri, host, path),
    }
}

/// Windows' reading of the path part (RFC 8089 E.2, E.3).
fn windows_path(uri: &str, host: Option<&str>, path: &str) -> Result<Vec<u8>, String> {
    let decoded = String::from_utf8(percent_decode(path)?)
        .map_err(|_| format!("\"{uri}\" decodes to a path that is not UTF-8"))?;
    refuse_nul(decoded.as_bytes(), uri)?;
    let backslashed = |text: &str| text.replace('/', "\\");
    if let Some(host) = host {
        // file://server/share/dir: a UNC path; the share is the first segment.
        let host = String::from_utf8(percent_decode(host)?)
            .map_err(|_| format!("\"{uri}\" names a host that is not UTF-8"))?;
        return unc_path(uri, &host, decoded.strip_prefix('/').unwrap_or(""));
    }
    if let Some(unc) = decoded.strip_prefix("//") {
        // file:////server/share/dir: the UNC path written with an empty authority.
        let (server, share_and_path) = unc.split_once('/').unwrap_or((unc, ""));
        return unc_path(uri, server, share_and_path);
    }
    // `/C:/dir`, `C:/dir` and the old `/C|/dir`: a drive letter, a colon (or bar), then a
    // slash or nothing.
    let drive_path = decoded.strip_prefix('/').unwrap_or(&decoded);
    let mut chars = drive_path.chars();
    if let (Some(letter), Some(':' | '|')) = (chars.next(), chars.next()) {
        let after = chars.as_str();
        if letter.is_ascii_alphabetic()
            && (after.is_empty() || after.starts_with('/'))
            && !after.contains(':')
        {
            let tail = if after.is_empty() { "/" } else { after };
            return Ok(
                format!("{}:{}", letter.to_ascii_uppercase(), backslashed(tail)).into_bytes(),
            );
        }
    }
    if decoded.contains(':') {
        // `C:x` is a drive-relative name and a colon is no part of any other Windows name.
        Err(format!("\"{uri}\" has a ':' that is not a drive letter's"))
    } else if decoded.starts_with('/') {
        // No drive: the path is rooted on the drive of the current directory.
        Ok(backslashed(&decoded).into_bytes())
    } else {
        Err(format!("\"{uri}\" has no absolute path"))
    }
}

/// `\\server\share\rest`; refused without a share (a server alone is no directory).
fn unc_path(uri: &str, server: &str, share_and_path: &str) -> Result<Vec<u8>, String> {
    if server.contains(['\\', ':', '@']) {
        return Err(format!(
            "\"{uri}\" names \"{server}\", which is no host name (user names and ports are not \
             part of a UNC location)"
        ));
    }
    let share = share_and_path.split('/').next().unwrap_or("");
    if server.is_empty() || share.is_empty() {
        return Err(format!(
            "\"{uri}\" names the host \"{server}\" but no share: a UNC location is \
             file://server/share/path"
        ));
    }
    Ok(format!("\\\\{server}\\{}", share_and_path.replace('/', "\\")).into_bytes())
}

fn refuse_nul(decoded: &[u8], uri: &str) -> Result<(), String> {
    if decoded.contains(&0) {
        Err(format!("\"{uri}\" holds an escaped NUL (%00)"))
    } else {
        Ok(())
    }
}

#[cfg(unix)]
fn native_os_string(bytes: Vec<u8>, _uri: &str) -> Result<std::ffi::OsString, String> {
    // POSIX paths are bytes: a name that is not UTF-8 is still a file's name.
    use std::os::unix::ffi::OsStringExt;
    Ok(std::ffi::OsString::from_vec(bytes))
}

#[cfg(not(unix))]
fn native_os_string(bytes: Vec<u8>, uri: &str) -> Result<std::ffi::OsString, String> {
    String::from_utf8(bytes)
        .map(Into::into)
        .map_err(|_| format!("\"{uri}\" decodes to a path that is not UTF-8"))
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
                .filter(|pair| pair.bytes().all(|digit| digit.is_ascii_hexdigit()))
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

    fn posix(uri: &str) -> Result<String, String> {
        file_uri_to_native(uri, PathRules::Posix)
            .map(|bytes| String::from_utf8_lossy(&bytes).into())
    }

    fn windows(uri: &str) -> Result<String, String> {
        file_uri_to_native(uri, PathRules::Windows)
            .map(|bytes| String::from_utf8_lossy(&bytes).into())
    }

    #[test]
    fn posix_rules_decode_the_usual_forms() {
        for uri in [
            "file:///tmp/a%20b/resources",
            "file:/tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources",
            "file://LOCALHOST/tmp/a%20b/resources",
            "FILE:///tmp/a b/resources",
            "file:///tmp/a%20b/resources?query#fragment",
        ] {
            assert_eq!(posix(uri).as_deref(), Ok("/tmp/a b/resources"), "{uri}");
        }
        assert_eq!(posix("file:///").as_deref(), Ok("/"));
        assert_eq!(posix("file:///x/%C3%A9/").as_deref(), Ok("/x/é/"));
        assert_eq!(posix("file:///x/100%25/").as_deref(), Ok("/x/100%/"));
        assert_eq!(posix("file:///x/a%23b").as_deref(), Ok("/x/a#b"));
        // A drive letter means nothing on POSIX: it is a directory named "C:".
        assert_eq!(posix("file:///C:/dir").as_deref(), Ok("/C:/dir"));
        // Not UTF-8, still a POSIX file name.
        assert_eq!(
            file_uri_to_native("file:///x/%FF", PathRules::Posix),
            Ok(b"/x/\xFF".to_vec())
        );
    }

    #[test]
    fn posix_rules_refuse_what_is_no_local_file() {
        for uri in [
            "http://x/y",
            "file://server/share",
            "file:relative",
            "file:C:/dir",
            "file:///bad%2",
            "file:///bad%zz",
            "file:///bad%+1",
            "file:///nul%00here",
            "",
            "fil",
        ] {
            assert!(posix(uri).is_err(), "{uri}");
        }
        let remote = posix("file://server/share/dir").unwrap_err();
        assert!(remote.contains("remote host \"server\""), "{remote}");
    }

    #[test]
    fn windows_rules_decode_drive_letters_spaces_and_escapes() {
        for uri in [
            "file:///C:/Program%20Files/Tool/resources",
            "file:/C:/Program%20Files/Tool/resources",
            "file://localhost/C:/Program%20Files/Tool/resources",
            "file:C:/Program%20Files/Tool/resources",
            "file:///c:/Program Files/Tool/resources",
            "file:///C%3A/Program%20Files/Tool/resources",
            "file:///C|/Program%20Files/Tool/resources",
            "FILE:///C:/Program%20Files/Tool/resources#x",
        ] {
            assert_eq!(
                windows(uri).as_deref(),
                Ok(r"C:\Program Files\Tool\resources"),
                "{uri}"
            );
        }
        assert_eq!(windows("file:///D:/").as_deref(), Ok(r"D:\"));
        assert_eq!(windows("file:///D:").as_deref(), Ok(r"D:\"));
        assert_eq!(
            windows("file:///Z:/tmp/x/%C3%A9/").as_deref(),
            Ok(r"Z:\tmp\x\é\")
        );
        // No drive: rooted on the current directory's drive.
        assert_eq!(windows("file:///tmp/res").as_deref(), Ok(r"\tmp\res"));
        // `C:x` is a drive-relative name, not an absolute path.
        for uri in ["file:///C:x/dir", "file:///dir/a:b"] {
            assert!(windows(uri).unwrap_err().contains("drive letter"), "{uri}");
        }
    }

    #[test]
    fn windows_rules_handle_unc_hosts() {
        for uri in [
            "file://server/share/FMUs/Track/resources",
            "file:////server/share/FMUs/Track/resources",
            "file://server/share/FMUs%2FTrack/resources",
        ] {
            assert_eq!(
                windows(uri).as_deref(),
                Ok(r"\\server\share\FMUs\Track\resources"),
                "{uri}"
            );
        }
        assert_eq!(
            windows("file://server/share").as_deref(),
            Ok(r"\\server\share")
        );
        for uri in ["file://server", "file://server/", "file:////server"] {
            let refused = windows(uri).unwrap_err();
            assert!(refused.contains("no share"), "{uri}: {refused}");
        }
        for uri in ["file://server:445/share", "file://user@server/share"] {
            let refused = windows(uri).unwrap_err();
            assert!(refused.contains("no host name"), "{uri}: {refused}");
        }
    }

    #[test]
    fn windows_rules_refuse_bad_text() {
        for uri in [
            "http://x/y",
            "file:relative",
            "file:///C:/bad%2",
            "file:///C:/bad%zz",
            "file:///C:/nul%00",
            "file:///C:/not-utf8-%FF",
            "",
        ] {
            assert!(windows(uri).is_err(), "{uri}");
        }
    }

    #[test]
    fn the_host_rules_give_a_path() {
        #[cfg(unix)]
        assert_eq!(
            file_uri_to_path("file:///tmp/a%20b"),
            Ok(PathBuf::from("/tmp/a b"))
        );
        #[cfg(windows)]
        assert_eq!(
            file_uri_to_path("file:///C:/a%20b"),
            Ok(PathBuf::from(r"C:\a b"))
        );
        assert!(file_uri_to_path("file://server").is_err());
    }
}
