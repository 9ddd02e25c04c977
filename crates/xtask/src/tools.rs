//! Installs what a fresh machine lacks, saying what and why, and nothing on a
//! second run: every check looks for the exact thing the later steps use.

use std::env;
use std::ffi::OsString;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::SystemTime;

use anyhow::{bail, Context, Result};

use crate::cmd;
use crate::Repo;

/// wasm-pack release that `dist` and `test` are written against.
pub const WASM_PACK_VERSION: &str = "0.15.1";
/// Must equal the `wasm-bindgen` crate version in Cargo.lock, or the CLI rejects the wasm.
pub const WASM_BINDGEN_VERSION: &str = "0.2.130";
/// Debian's Chromium, the only browser this machine can get.
pub const CHROMIUM: &str = "/usr/bin/chromium";
/// Debian's ChromeDriver, matching [`CHROMIUM`].
pub const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// Which groups of tools a subcommand needs beyond those of `dist`.
#[derive(Clone, Copy)]
pub struct Needs {
    /// The thumbv7em target, for the no_std build.
    pub no_std_target: bool,
    /// Chromium and ChromeDriver, for wasm-bindgen-test and e2e.
    pub browser: bool,
}

impl Needs {
    /// What `dist` and `serve` need.
    pub const DIST: Needs = Needs {
        no_std_target: false,
        browser: false,
    };
    /// What `test` needs.
    pub const TEST: Needs = Needs {
        no_std_target: true,
        browser: true,
    };
}

/// Cargo's bin directory, where `cargo install` puts wasm-pack and wasm-bindgen.
fn cargo_bin_dir() -> PathBuf {
    let home = env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env::var_os("HOME").unwrap_or_default()).join(".cargo"));
    home.join("bin")
}

/// Puts Cargo's bin directory first on PATH, so tools installed by `cargo install`
/// are found by us and by every child even when the login shell did not add it.
pub fn put_cargo_bin_on_path() {
    prepend_path(&cargo_bin_dir());
}

/// A PATH with `dir` in front, for a child that needs one directory's tools to win.
pub fn path_with(dir: &Path) -> OsString {
    let mut dirs = vec![dir.to_path_buf()];
    dirs.extend(env::split_paths(&env::var_os("PATH").unwrap_or_default()).filter(|d| d != dir));
    env::join_paths(dirs).expect("PATH entries contain no separator")
}

fn prepend_path(dir: &Path) {
    let path = path_with(dir);
    // Set before any thread starts, so no other thread reads the environment meanwhile.
    env::set_var("PATH", path);
}

/// Installs whatever of `needs` (and of `dist`) is missing.
pub fn ensure(repo: &Repo, needs: Needs) -> Result<()> {
    ensure_rust_target("wasm32-unknown-unknown", "the wasm crate is built for it")?;
    if needs.no_std_target {
        ensure_rust_target(
            "thumbv7em-none-eabihf",
            "a bare-metal target proves the physics crate is no_std",
        )?;
    }
    ensure_cargo_tool(
        "wasm-pack",
        WASM_PACK_VERSION,
        "wasm-pack",
        "builds the wasm package into dist/pkg",
    )?;
    ensure_cargo_tool(
        "wasm-bindgen",
        WASM_BINDGEN_VERSION,
        "wasm-bindgen-cli",
        "wasm-pack and the wasm test runner need the CLI matching the wasm-bindgen crate",
    )?;
    // Same package as wasm-bindgen, but a half-removed install can lack it.
    if tool_version("wasm-bindgen-test-runner").as_deref() != Some(WASM_BINDGEN_VERSION) {
        install_cargo_tool(
            "wasm-bindgen-cli",
            WASM_BINDGEN_VERSION,
            "wasm-bindgen-test-runner runs the wasm tests in Chromium; it is missing or another version",
            true,
        )?;
    }
    ensure_npm_packages(repo)?;
    if needs.browser {
        ensure_chromium()?;
    }
    Ok(())
}

fn ensure_rust_target(target: &str, why: &str) -> Result<()> {
    let installed = cmd::probe(Command::new("rustup").args(["target", "list", "--installed"]))
        .context("`rustup target list --installed` failed; is rustup installed?")?;
    if installed.lines().any(|line| line.trim() == target) {
        return Ok(());
    }
    println!("installing Rust target {target} ({why})");
    cmd::run(Command::new("rustup").args(["target", "add", target]))
}

/// Second word of `TOOL --version` (`wasm-pack 0.15.1` → `0.15.1`), if it runs.
fn tool_version(bin: &str) -> Option<String> {
    let out = cmd::probe(Command::new(bin).arg("--version"))?;
    out.split_whitespace().nth(1).map(str::to_owned)
}

fn ensure_cargo_tool(bin: &str, version: &str, krate: &str, why: &str) -> Result<()> {
    match tool_version(bin) {
        Some(found) if found == version => Ok(()),
        Some(found) => install_cargo_tool(
            krate,
            version,
            &format!("{why}; found {bin} {found}"),
            false,
        ),
        None => install_cargo_tool(krate, version, why, false),
    }
}

/// `force` reinstalls even when cargo records that version as installed.
fn install_cargo_tool(krate: &str, version: &str, why: &str, force: bool) -> Result<()> {
    println!("installing {krate} {version} with cargo install ({why})");
    let mut c = Command::new("cargo");
    // Not --locked: the crate's own lock file does not resolve on this registry snapshot.
    c.args(["install", &format!("{krate}@{version}")]);
    if force {
        c.arg("--force");
    }
    cmd::run(&mut c)
}

fn mtime(path: &Path) -> Option<SystemTime> {
    fs::metadata(path).and_then(|m| m.modified()).ok()
}

/// Files the later steps read from node_modules; any missing one means a broken install.
const NPM_FILES: &[&str] = &[
    "node_modules/.bin/wasm-opt",
    "node_modules/.bin/esbuild",
    "node_modules/uplot/dist/uPlot.esm.js",
    "node_modules/uplot/dist/uPlot.min.css",
    "node_modules/playwright-core/package.json",
];

fn ensure_npm_packages(repo: &Repo) -> Result<()> {
    let lock = repo.root.join("package-lock.json");
    // npm rewrites its hidden lock file on every install, so it dates the install.
    let installed = mtime(&repo.root.join("node_modules/.package-lock.json"));
    let reason = if !repo.root.join("node_modules").is_dir() {
        Some("node_modules is missing")
    } else if installed.is_none() || installed < mtime(&lock) {
        Some("node_modules is older than package-lock.json")
    } else if NPM_FILES.iter().any(|f| !repo.root.join(f).exists()) {
        Some("node_modules lacks a file the build uses")
    } else {
        None
    };
    let Some(reason) = reason else { return Ok(()) };
    println!(
        "installing npm packages with npm ci ({reason}; uPlot is vendored into dist/, \
         binaryen's wasm-opt optimises the wasm, esbuild bundles the single-file page, \
         playwright-core drives the e2e tests)"
    );
    cmd::run(Command::new("npm").arg("ci").current_dir(&repo.root))
}

fn ensure_chromium() -> Result<()> {
    if Path::new(CHROMIUM).exists() && Path::new(CHROMEDRIVER).exists() {
        return Ok(());
    }
    println!(
        "installing Debian packages chromium and chromium-driver \
         (headless browser for the wasm-bindgen tests and the e2e tests)"
    );
    let root = cmd::probe(Command::new("id").arg("-u")).is_some_and(|uid| uid.trim() == "0");
    let apt = |args: &[&str]| {
        let mut c = if root {
            let mut c = Command::new("apt-get");
            c.env("DEBIAN_FRONTEND", "noninteractive");
            c
        } else {
            // sudo drops the caller's environment, so pass the variable through env(1).
            let mut c = Command::new("sudo");
            c.args(["env", "DEBIAN_FRONTEND=noninteractive", "apt-get"]);
            c
        };
        c.args(args);
        c
    };
    cmd::run(&mut apt(&["update"]))?;
    cmd::run(&mut apt(&["install", "-y", "chromium", "chromium-driver"]))?;
    for path in [CHROMIUM, CHROMEDRIVER] {
        if !Path::new(path).exists() {
            bail!("{path} is still missing after installing chromium and chromium-driver");
        }
    }
    Ok(())
}
