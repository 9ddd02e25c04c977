//! Child processes: echoed before they run so a log shows what failed, and
//! checked so a failure stops the run.

use std::process::{Command, Stdio};

use anyhow::{bail, Context, Result};

/// The command line as a person would type it, for logs and error messages.
pub fn display(cmd: &Command) -> String {
    let mut line = String::new();
    for (key, value) in cmd.get_envs() {
        let Some(value) = value else { continue };
        let value = value.to_string_lossy();
        if key == "PATH" {
            // Only the prepended directory is news; the rest is the caller's PATH.
            let first = value.split(':').next().unwrap_or_default();
            line.push_str(&format!("PATH={first}:$PATH "));
        } else {
            line.push_str(&format!("{}={value} ", key.to_string_lossy()));
        }
    }
    line.push_str(&cmd.get_program().to_string_lossy());
    for arg in cmd.get_args() {
        let arg = arg.to_string_lossy();
        if arg.contains(' ') || arg.contains('\'') || arg.is_empty() {
            line.push_str(&format!(" \"{arg}\""));
        } else {
            line.push(' ');
            line.push_str(&arg);
        }
    }
    line
}

/// Runs a command with its output streaming through; errors unless it exits 0.
pub fn run(cmd: &mut Command) -> Result<()> {
    let line = display(cmd);
    println!("$ {line}");
    let status = cmd
        .status()
        .with_context(|| format!("could not start `{line}`"))?;
    if !status.success() {
        bail!("`{line}` failed ({status})");
    }
    Ok(())
}

/// Stdout of a command that exited 0, or `None` if it is missing or failed: for probing tools.
pub fn probe(cmd: &mut Command) -> Option<String> {
    let out = cmd
        .stdin(Stdio::null())
        .stderr(Stdio::null())
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Writes the machine's dirty page cache to disk before a browser starts.
///
/// Added while chasing a first page load that hung for over 90 s after a fresh clone's
/// build: 3 GB written with `dd` reproduced it and `sync` (under a second) seemed to cure
/// it. The cause turned out to be tiny_http's task pool (see `serve.rs`, now on std), so
/// this is belt and braces: cheap, and it keeps build write-back out of browser timings.
/// Best effort: without `sync`, go on.
pub fn flush_disk_writes() {
    let _ = Command::new("sync").status();
}
