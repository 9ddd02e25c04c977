//! `cargo xtask …`: the project's one entry point for building the site,
//! serving it, and running every test from a fresh machine.

mod bench;
mod cmd;
mod dist;
mod serve;
mod single_file;
mod test;
mod tools;

use std::net::{Ipv4Addr, SocketAddr};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use clap::{Parser, Subcommand};

/// Command-line interface of `cargo xtask`.
#[derive(Parser)]
#[command(
    name = "cargo xtask",
    bin_name = "cargo xtask",
    about = "Build, serve, test and bench the cart-pendulum project"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// The subcommands; each installs the tools it needs that are missing.
#[derive(Subcommand)]
enum Command {
    /// Build the static site (wasm package, page, vendored uPlot) into dist/.
    Dist,
    /// Build dist/, then serve it on 127.0.0.1 with the production CSP.
    Serve {
        /// Port to listen on; 0 picks a free one.
        #[arg(long, default_value_t = 8000)]
        port: u16,
    },
    /// Run every check and test: fmt, clippy, native, no_std, wasm, dist, e2e.
    Test {
        /// Run only the steps whose name contains this text (tools are still ensured),
        /// e.g. `--only e2e` to rerun the browser tests against the current dist/.
        #[arg(long, value_name = "TEXT")]
        only: Option<String>,
        /// Run only the e2e files whose name contains this text, e.g. `--only e2e --e2e soak`.
        #[arg(long, value_name = "TEXT")]
        e2e: Option<String>,
    },
    /// Native and in-browser performance figures against their budgets; writes bench/RESULTS.md.
    Bench,
}

/// Paths of the repository, fixed at build time so `cargo xtask` works from any directory.
pub struct Repo {
    /// The workspace root.
    pub root: PathBuf,
}

impl Repo {
    fn locate() -> Self {
        // crates/xtask → the workspace root, two levels up.
        let root = Path::new(env!("CARGO_MANIFEST_DIR"))
            .ancestors()
            .nth(2)
            .expect("xtask lives at <root>/crates/xtask")
            .to_path_buf();
        Repo { root }
    }

    /// Output directory of `dist`, what `serve` and the e2e tests serve.
    pub fn dist(&self) -> PathBuf {
        self.root.join("dist")
    }

    /// The wasm-bindgen crate; optional so the rest runs while it is being written.
    pub fn wasm_crate(&self) -> PathBuf {
        self.root.join("crates/cart-pendulum-wasm")
    }

    /// Whether the wasm crate exists yet (its steps are skipped with a note otherwise).
    pub fn has_wasm_crate(&self) -> bool {
        self.wasm_crate().join("Cargo.toml").is_file()
    }

    /// The crates built for wasm32 with wasm-bindgen, as `(package, directory)`: each is
    /// linted for wasm32 and runs its wasm-bindgen-test suite in headless Chromium.
    pub fn wasm_crates(&self) -> Vec<(&'static str, PathBuf)> {
        vec![
            ("cart-pendulum-wasm", self.wasm_crate()),
            ("cart-pendulum-gif", self.gif_crate()),
            ("cart-pendulum-lab", self.lab_crate()),
        ]
    }

    /// The lab crate: the theory lab and the sweeps, a second wasm module beside the main one.
    pub fn lab_crate(&self) -> PathBuf {
        self.root.join("crates/cart-pendulum-lab")
    }

    /// The GIF encoder crate, a second wasm module the page loads only to export a GIF.
    pub fn gif_crate(&self) -> PathBuf {
        self.root.join("crates/cart-pendulum-gif")
    }

    /// npm's executables (binaryen's wasm-opt among them).
    pub fn node_bin(&self) -> PathBuf {
        self.root.join("node_modules/.bin")
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let repo = Repo::locate();
    match run(cli.command, &repo) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

fn run(command: Command, repo: &Repo) -> Result<()> {
    tools::put_cargo_bin_on_path();
    match command {
        Command::Dist => {
            tools::ensure(repo, tools::Needs::DIST)?;
            dist::run(repo)
        }
        Command::Serve { port } => {
            tools::ensure(repo, tools::Needs::DIST)?;
            dist::run(repo)?;
            let server = serve::start(
                &repo.dist(),
                SocketAddr::from((Ipv4Addr::LOCALHOST, port)),
                true,
            )?;
            println!("Serving http://{}/", server.addr());
            server.wait();
            Ok(())
        }
        Command::Test { only, e2e } => {
            if let Some(text) = e2e {
                std::env::set_var(test::E2E_FILTER_VAR, text);
            }
            test::run(repo, only.as_deref())
        }
        Command::Bench => bench::run(repo),
    }
}
