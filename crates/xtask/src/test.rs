//! `cargo xtask test`: every check the project has, in the order CI runs them,
//! stopping at the first failure and naming it.

use std::fs;
use std::net::{Ipv4Addr, SocketAddr};
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};

use crate::{cmd, dist, serve, tools, Repo};

/// A named step of the test run.
type Step = (&'static str, fn(&Repo) -> Result<()>);

/// Cheap, local checks first, so a formatting slip fails in seconds, not after a browser run.
const STEPS: &[Step] = &[
    ("ensure tools", |repo| {
        tools::ensure(repo, tools::Needs::TEST)
    }),
    ("cargo fmt --all --check", fmt),
    ("clippy (workspace, native)", clippy_native),
    ("clippy (wasm crates, wasm32)", clippy_wasm),
    ("cargo test --workspace", test_native),
    (
        "no_std build (cart-pendulum, thumbv7em-none-eabihf)",
        no_std,
    ),
    ("wasm-bindgen tests (headless Chromium)", test_wasm),
    ("dist", dist::run),
    ("e2e tests (node --test, headless Chromium)", e2e),
];

/// The Chromium flags every browser run uses, kept once for the e2e tests, the bench and here.
const CHROMIUM_FLAGS: &str = "tests/chromium-flags.json";

/// Set by `cargo xtask test --e2e TEXT`: only e2e files whose name contains TEXT run.
pub const E2E_FILTER_VAR: &str = "CART_PENDULUM_E2E";

/// Per-test limit for e2e tests: generous for a page run on 2 cores, finite for a hang.
const E2E_TEST_TIMEOUT: &str = "--test-timeout=180000";

/// Runs all steps (or, with `only`, the tools step and those whose name contains it); the
/// error names the first that failed.
pub fn run(repo: &Repo, only: Option<&str>) -> Result<()> {
    for (i, (name, step)) in STEPS.iter().enumerate() {
        if let Some(text) = only {
            if i > 0 && !name.contains(text) {
                continue;
            }
        }
        println!("\n==> {name}");
        if let Err(err) = step(repo) {
            bail!("step {}/{} `{name}` failed: {err:#}", i + 1, STEPS.len());
        }
    }
    match only {
        None => println!("\n==> all {} steps passed", STEPS.len()),
        Some(text) => println!("\n==> the steps matching `{text}` passed"),
    }
    Ok(())
}

fn cargo(repo: &Repo, args: &[&str]) -> Command {
    let mut c = Command::new("cargo");
    c.args(args).current_dir(&repo.root);
    c
}

fn fmt(repo: &Repo) -> Result<()> {
    cmd::run(&mut cargo(repo, &["fmt", "--all", "--check"]))
}

fn clippy_native(repo: &Repo) -> Result<()> {
    cmd::run(&mut cargo(
        repo,
        &[
            "clippy",
            "--workspace",
            "--all-targets",
            "--",
            "-D",
            "warnings",
        ],
    ))
}

fn clippy_wasm(repo: &Repo) -> Result<()> {
    for (package, dir) in repo.wasm_crates() {
        if !dir.join("Cargo.toml").is_file() {
            bail!(
                "{} is missing: the wasm crates are part of the project",
                dir.display()
            );
        }
        cmd::run(&mut cargo(
            repo,
            &[
                "clippy",
                "-p",
                package,
                "--target",
                "wasm32-unknown-unknown",
                "--all-targets",
                "--",
                "-D",
                "warnings",
            ],
        ))?;
    }
    Ok(())
}

fn test_native(repo: &Repo) -> Result<()> {
    // --show-output lets the fuzz run's "fuzz: N cases …" line reach the log; no other
    // passing test prints.
    cmd::run(&mut cargo(
        repo,
        &["test", "--workspace", "--", "--show-output"],
    ))
}

fn no_std(repo: &Repo) -> Result<()> {
    // A target with no std at all: any std use in the crate or its deps fails to link.
    cmd::run(&mut cargo(
        repo,
        &[
            "build",
            "-p",
            "cart-pendulum",
            "--target",
            "thumbv7em-none-eabihf",
        ],
    ))
}

/// Whether any Rust source of the crate mentions `wasm_bindgen_test`.
fn has_wasm_tests(dir: &Path) -> bool {
    let Ok(entries) = fs::read_dir(dir) else {
        return false;
    };
    entries.flatten().any(|entry| {
        let path = entry.path();
        if path.is_dir() {
            path.file_name().is_none_or(|n| n != "target") && has_wasm_tests(&path)
        } else {
            path.extension().is_some_and(|e| e == "rs")
                && fs::read_to_string(&path).is_ok_and(|s| s.contains("wasm_bindgen_test"))
        }
    })
}

/// Version of a package as locked in Cargo.lock.
fn locked_version(repo: &Repo, package: &str) -> Option<String> {
    let lock = fs::read_to_string(repo.root.join("Cargo.lock")).ok()?;
    let mut lines = lock.lines();
    while let Some(line) = lines.next() {
        if line.trim() == format!("name = \"{package}\"") {
            let version = lines.next()?.trim().strip_prefix("version = \"")?;
            return Some(version.trim_end_matches('"').to_owned());
        }
    }
    None
}

/// Writes the ChromeDriver capabilities for wasm-bindgen-test-runner: Debian's Chromium,
/// headless, with the flags of [`CHROMIUM_FLAGS`].
fn webdriver_json(repo: &Repo) -> Result<PathBuf> {
    let flags_path = repo.root.join(CHROMIUM_FLAGS);
    let text = fs::read_to_string(&flags_path)
        .with_context(|| format!("reading {}", flags_path.display()))?;
    let flags: serde_json::Value =
        serde_json::from_str(&text).with_context(|| format!("parsing {}", flags_path.display()))?;
    let Some(shared) = flags["args"].as_array() else {
        bail!("{} has no \"args\" list", flags_path.display());
    };
    // Playwright adds --headless by itself; ChromeDriver needs to be told.
    let mut args = vec![serde_json::Value::from("--headless")];
    args.extend(shared.iter().cloned());
    let capabilities = serde_json::json!({
        "goog:chromeOptions": { "binary": tools::CHROMIUM, "args": args }
    });
    let dir = repo.root.join("target/xtask");
    fs::create_dir_all(&dir)?;
    let path = dir.join("webdriver.json");
    fs::write(&path, serde_json::to_string_pretty(&capabilities)?)
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

fn test_wasm(repo: &Repo) -> Result<()> {
    let crates: Vec<_> = repo.wasm_crates().into_iter().collect();
    // A wasm crate without wasm_bindgen_test tests means they were lost, not that none apply.
    if let Some((_, dir)) = crates
        .iter()
        .find(|(_, dir)| !(dir.join("Cargo.toml").is_file() && has_wasm_tests(dir)))
    {
        bail!("{} has no wasm_bindgen_test tests", dir.display());
    }
    if crates.is_empty() {
        return Ok(());
    }
    match locked_version(repo, "wasm-bindgen") {
        Some(v) if v == tools::WASM_BINDGEN_VERSION => {}
        found => bail!(
            "Cargo.lock has wasm-bindgen {}, but the test runner is {}; pin the crate to ={}",
            found.as_deref().unwrap_or("(none)"),
            tools::WASM_BINDGEN_VERSION,
            tools::WASM_BINDGEN_VERSION
        ),
    }
    let webdriver = webdriver_json(repo)?;
    for (package, _) in crates {
        // cargo test directly, not `wasm-pack test`: nothing here may try a download.
        // `--tests` leaves doc tests to the native run; the wasm runner cannot execute them.
        cmd::run(
            cargo(
                repo,
                &[
                    "test",
                    "-p",
                    package,
                    "--target",
                    "wasm32-unknown-unknown",
                    "--tests",
                ],
            )
            .env(
                "CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER",
                "wasm-bindgen-test-runner",
            )
            .env("WASM_BINDGEN_USE_BROWSER", "1")
            .env("CHROMEDRIVER", tools::CHROMEDRIVER)
            .env("WASM_BINDGEN_TEST_WEBDRIVER_JSON", &webdriver),
        )?;
    }
    Ok(())
}

/// `*.test.mjs` files under `dir`, sorted, so the run order is stable.
fn e2e_files(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let Ok(entries) = fs::read_dir(dir) else {
        return found;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            found.extend(e2e_files(&path));
        } else if path.to_string_lossy().ends_with(".test.mjs") {
            found.push(path);
        }
    }
    found.sort();
    found
}

fn e2e(repo: &Repo) -> Result<()> {
    let mut files = e2e_files(&repo.root.join("tests/e2e"));
    if files.is_empty() {
        bail!("no tests/e2e/*.test.mjs found: the browser tests are missing");
    }
    // `--e2e soak` (CART_PENDULUM_E2E=soak) runs only the files whose name contains it.
    if let Ok(text) = std::env::var(E2E_FILTER_VAR) {
        files.retain(|f| {
            f.file_name()
                .is_some_and(|n| n.to_string_lossy().contains(&text))
        });
        if files.is_empty() {
            bail!("no tests/e2e/*.test.mjs file name contains `{text}`");
        }
    }
    // `--only e2e` on a fresh clone has no dist/ yet: build it rather than fail on a 404.
    if !repo.dist().join("index.html").is_file() {
        println!("dist/ is missing: building it first");
        dist::run(repo)?;
    }
    let server = serve::start(
        &repo.dist(),
        SocketAddr::from((Ipv4Addr::LOCALHOST, 0)),
        false,
    )?;
    let url = format!("http://{}/", server.addr());
    println!("serving dist/ at {url}");
    cmd::flush_disk_writes();
    // Node 20's runner takes files, not globs, so pass them explicitly. A failed test
    // that leaves a browser open must not keep the run alive until CI's time limit:
    // each test gets a timeout, and each file's process exits when its tests are done.
    let result = cmd::run(
        Command::new("node")
            .args([
                "--test",
                "--test-concurrency=1",
                "--test-force-exit",
                E2E_TEST_TIMEOUT,
            ])
            .args(
                files
                    .iter()
                    .map(|f| f.strip_prefix(&repo.root).unwrap_or(f)),
            )
            .current_dir(&repo.root)
            .env("CART_PENDULUM_URL", &url)
            .env("CHROMIUM", tools::CHROMIUM),
    );
    server.stop();
    result
}
