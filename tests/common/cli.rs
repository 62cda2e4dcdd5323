//! Running the built `cellc` from the reliability tests: the command, temporary paths, the
//! panic check and signals, shared by `tests/reliability.rs` and `tests/reliability_third.rs`.

// Each user uses some of these.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The built binary, without colour, run from the repository root.
pub fn cellc() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_cellc"));
    c.env("NO_COLOR", "1")
        .env_remove("CLICOLOR_FORCE")
        .current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// A path in the temporary directory, unique to this test process, with nothing there.
pub fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cellc-rel-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let _ = std::fs::remove_file(&d);
    d
}

/// A path in the repository.
pub fn root(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// What a run wrote on stderr.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Fails the test when the run panicked (its stderr shown, at most 2000 characters).
pub fn no_panic(o: &Output) {
    let e = stderr(o);
    assert!(
        !e.contains("panicked") && o.status.code() != Some(101),
        "panic: {}",
        e.chars().take(2000).collect::<String>()
    );
}

/// Sends `signal` (`-INT`, `-TERM`) to `pid`.
pub fn kill(pid: u32, signal: &str) {
    let ok = Command::new("kill")
        .args([signal, &pid.to_string()])
        .status()
        .expect("run kill")
        .success();
    assert!(ok, "kill {signal} {pid}");
}
