//! fmuResourceLocation arrives as a URI. Accepts file:///path, file:/path and
//! file://localhost/path, percent-decoded; anything else is refused with a reason.

use std::path::PathBuf;

fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s
                .get(i + 1..i + 3)
                .ok_or_else(|| format!("truncated percent escape in \"{s}\""))?;
            out.push(
                u8::from_str_radix(hex, 16)
                    .map_err(|_| format!("bad percent escape %{hex} in \"{s}\""))?,
            );
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("\"{s}\" does not decode to UTF-8"))
}

/// The local directory named by a file URI.
pub fn resource_dir(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("fmuResourceLocation \"{uri}\" is not a file: URI"))?;
    let path = if let Some(authority_path) = rest.strip_prefix("//") {
        // file://host/path: only an empty host or localhost is local.
        let slash = authority_path.find('/').unwrap_or(authority_path.len());
        let host = &authority_path[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "fmuResourceLocation \"{uri}\" names a remote host \"{host}\""
            ));
        }
        &authority_path[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!(
            "fmuResourceLocation \"{uri}\" has no absolute path"
        ));
    }
    Ok(PathBuf::from(percent_decode(path)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepted_forms() {
        for (uri, path) in [
            ("file:///tmp/a%20b/resources", "/tmp/a b/resources"),
            ("file:/tmp/x/resources/", "/tmp/x/resources/"),
            ("file://localhost/opt/r", "/opt/r"),
            ("file:///C%3A/%E2%82%AC", "/C:/€"),
        ] {
            assert_eq!(resource_dir(uri).unwrap(), PathBuf::from(path), "{uri}");
        }
    }

    #[test]
    fn refused_forms() {
        for uri in [
            "http://x/y",
            "file://server/share",
            "file:relative",
            "file:///a%2",
            "file:///a%zz",
        ] {
            assert!(resource_dir(uri).is_err(), "{uri}");
        }
    }
}
