//! Every command line the README shows runs as shown, so the README cannot drift from the CLI.

use std::process::Command;

/// The arguments of each `cargo run -q -p cart-pendulum-cli -- …` line in README.md's shell
/// blocks, without its redirection, pipe or trailing comment.
fn readme_command_lines() -> Vec<Vec<String>> {
    const PREFIX: &str = "cargo run -q -p cart-pendulum-cli -- ";
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md");
    let readme = std::fs::read_to_string(path).expect("README.md at the repository root");
    let mut in_shell_block = false;
    let mut lines = Vec::new();
    for line in readme.lines() {
        if line.starts_with("```") {
            in_shell_block = !in_shell_block && line.trim_start_matches('`').starts_with("sh");
            continue;
        }
        let Some(rest) = line.trim().strip_prefix(PREFIX).filter(|_| in_shell_block) else {
            continue;
        };
        let command = rest
            .split(" #")
            .next()
            .and_then(|c| c.split(['>', '|']).next())
            .unwrap_or_default();
        lines.push(command.split_whitespace().map(str::to_owned).collect());
    }
    lines
}

#[test]
fn every_cli_line_in_the_readme_runs_and_writes_output() {
    let lines = readme_command_lines();
    // The four experiments at least; a README that lost them should fail here too.
    assert!(
        lines.len() >= 4,
        "found {} README command lines",
        lines.len()
    );
    for args in lines {
        let out = Command::new(env!("CARGO_BIN_EXE_cart-pendulum"))
            .args(&args)
            .output()
            .expect("the binary runs");
        assert!(
            out.status.success(),
            "README line `{}` failed: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            !out.stdout.is_empty(),
            "README line `{}` wrote nothing",
            args.join(" ")
        );
    }
}
