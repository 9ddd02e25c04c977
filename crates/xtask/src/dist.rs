//! `cargo xtask dist`: the static site in dist/, one function per step so a
//! new step (say, a single-file build) is one more entry in [`STEPS`].
//!
//! The site is built in a staging folder and swapped into dist/ only when
//! every step passed, so a running `serve` never shows a half-built or
//! over-budget site.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use flate2::write::GzEncoder;
use flate2::Compression;

use crate::{cmd, single_file, tools, Repo};

/// Budget for the gzipped wasm, what a visitor downloads.
pub const WASM_GZIP_LIMIT: u64 = 48 * 1024;

/// Path, inside the site, of the optimised module wasm-pack makes of `cart-pendulum-wasm`.
pub const WASM_FILE: &str = "pkg/cart_pendulum_wasm_bg.wasm";

/// What every step gets: the repository and the folder the site is being built in.
pub struct Build<'a> {
    /// The repository, for sources (web/, node_modules/, the wasm crate).
    pub repo: &'a Repo,
    /// The site under construction; becomes dist/ when all steps pass.
    pub out: PathBuf,
}

/// A named step of the build.
type Step = (&'static str, fn(&Build) -> Result<()>);

/// The build, in order; each later step may read what an earlier one wrote to `out`.
const STEPS: &[Step] = &[
    ("build wasm package (wasm-pack)", build_wasm),
    ("build GIF encoder package (wasm-pack)", build_gif_wasm),
    ("build lab package (wasm-pack)", build_lab_wasm),
    ("copy web/", copy_web),
    ("copy vendored uPlot", copy_vendor),
    ("check wasm size", check_wasm_size),
    ("single file cart-pendulum.html", build_single_file),
];

/// Budget for the gzipped GIF encoder, loaded only when the user exports a GIF.
pub const GIF_WASM_GZIP_LIMIT: u64 = 64 * 1024;

/// Path, inside the site, of the GIF encoder's optimised module.
pub const GIF_WASM_FILE: &str = "pkg-gif/cart_pendulum_gif_bg.wasm";

/// Budget for the gzipped lab module (theory lab and sweeps), the main module's own budget.
pub const LAB_WASM_GZIP_LIMIT: u64 = 48 * 1024;

/// Path, inside the site, of the lab's optimised module.
pub const LAB_WASM_FILE: &str = "pkg-lab/cart_pendulum_lab_bg.wasm";

/// The one-file page, inside the site.
pub const SINGLE_FILE: &str = "cart-pendulum.html";

/// Builds the site from scratch and replaces dist/ with it; expects [`tools::ensure`] to have run.
pub fn run(repo: &Repo) -> Result<()> {
    let scratch = repo.root.join("target/xtask");
    let build = Build {
        repo,
        out: scratch.join("dist-staging"),
    };
    // Start empty so files deleted from web/ do not linger in what is served.
    remove_dir(&build.out)?;
    fs::create_dir_all(&build.out).with_context(|| format!("creating {}", build.out.display()))?;
    for (name, step) in STEPS {
        println!("--> dist: {name}");
        step(&build).with_context(|| {
            format!(
                "dist step `{name}` failed (partial build left in {})",
                build.out.display()
            )
        })?;
    }
    publish(&build.out, &repo.dist(), &scratch.join("dist-old"))?;
    println!("dist/ is ready at {}", repo.dist().display());
    Ok(())
}

fn remove_dir(dir: &Path) -> Result<()> {
    if dir.exists() {
        fs::remove_dir_all(dir).with_context(|| format!("removing {}", dir.display()))?;
    }
    Ok(())
}

/// Swaps `staging` into `dist` with two renames, so dist/ is missing only between them.
fn publish(staging: &Path, dist: &Path, old: &Path) -> Result<()> {
    remove_dir(old)?;
    if dist.exists() {
        fs::rename(dist, old).with_context(|| format!("moving {} aside", dist.display()))?;
    }
    fs::rename(staging, dist)
        .with_context(|| format!("moving {} to {}", staging.display(), dist.display()))?;
    remove_dir(old)
}

fn build_wasm(b: &Build) -> Result<()> {
    if !b.repo.has_wasm_crate() {
        bail!("crates/cart-pendulum-wasm is missing: there is no page without it");
    }
    wasm_pack(b.repo, &b.repo.wasm_crate(), &b.out.join("pkg"))
}

fn build_lab_wasm(b: &Build) -> Result<()> {
    wasm_pack(b.repo, &b.repo.lab_crate(), &b.out.join("pkg-lab"))
}

fn build_gif_wasm(b: &Build) -> Result<()> {
    wasm_pack(b.repo, &b.repo.gif_crate(), &b.out.join("pkg-gif"))
}

/// `wasm-pack build --target web` of `krate` into `out_dir`: ES-module glue, which both the
/// served page and the single file's bundle import.
fn wasm_pack(repo: &Repo, krate: &Path, out_dir: &Path) -> Result<()> {
    cmd::run(
        Command::new("wasm-pack")
            .args(["build"])
            .arg(krate)
            .args(["--target", "web", "--release", "--out-dir"])
            .arg(out_dir)
            .args(["--no-typescript", "--no-pack", "--no-gitignore"])
            // Debian's wasm-opt is too old for current rustc output, and without one
            // on PATH wasm-pack tries a download that this network refuses.
            .env("PATH", tools::path_with(&repo.node_bin()))
            .current_dir(&repo.root),
    )?;
    // Package metadata is for npm publishing, not for the site.
    for name in [".gitignore", "package.json", "README.md"] {
        let path = out_dir.join(name);
        if path.exists() {
            fs::remove_file(&path).with_context(|| format!("removing {}", path.display()))?;
        }
    }
    Ok(())
}

/// dist/cart-pendulum.html: the page with its CSS, JS and wasm inlined, for file://.
fn build_single_file(b: &Build) -> Result<()> {
    let scratch = b.repo.root.join("target/xtask/single-file");
    let html = single_file::build(b.repo, &b.out, &scratch)?;
    let path = b.out.join(SINGLE_FILE);
    fs::write(&path, &html).with_context(|| format!("writing {}", path.display()))?;
    println!(
        "dist/{SINGLE_FILE}: {} bytes, {} bytes gzipped",
        html.len(),
        gzip_len(html.as_bytes())?
    );
    Ok(())
}

fn copy_web(b: &Build) -> Result<()> {
    let web = b.repo.root.join("web");
    if !web.is_dir() {
        bail!("{} is missing", web.display());
    }
    copy_tree(&web, &b.out)
}

/// Copies the directory `from` into `to`, recursively, creating `to`.
pub fn copy_tree(from: &Path, to: &Path) -> Result<()> {
    fs::create_dir_all(to).with_context(|| format!("creating {}", to.display()))?;
    for entry in fs::read_dir(from).with_context(|| format!("reading {}", from.display()))? {
        let entry = entry?;
        let dest = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_tree(&entry.path(), &dest)?;
        } else {
            fs::copy(entry.path(), &dest).with_context(|| {
                format!("copying {} to {}", entry.path().display(), dest.display())
            })?;
        }
    }
    Ok(())
}

fn copy_vendor(b: &Build) -> Result<()> {
    let vendor = b.out.join("vendor");
    fs::create_dir_all(&vendor)?;
    for name in ["uPlot.esm.js", "uPlot.min.css"] {
        let src = b.repo.root.join("node_modules/uplot/dist").join(name);
        fs::copy(&src, vendor.join(name))
            .with_context(|| format!("copying {} (did `npm ci` run?)", src.display()))?;
    }
    Ok(())
}

/// Gzipped length at best compression: a fair stand-in for what a server sends.
pub fn gzip_len(bytes: &[u8]) -> Result<u64> {
    let mut gz = GzEncoder::new(Vec::new(), Compression::best());
    gz.write_all(bytes)?;
    Ok(gz.finish()?.len() as u64)
}

fn check_wasm_size(b: &Build) -> Result<()> {
    check_size(&b.out, WASM_FILE, WASM_GZIP_LIMIT)?;
    check_size(&b.out, GIF_WASM_FILE, GIF_WASM_GZIP_LIMIT)?;
    check_size(&b.out, LAB_WASM_FILE, LAB_WASM_GZIP_LIMIT)
}

fn check_size(site: &Path, file: &str, limit: u64) -> Result<()> {
    let path = site.join(file);
    let bytes = fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
    let gz = gzip_len(&bytes)?;
    println!(
        "dist/{file}: {} bytes raw, {gz} bytes gzipped (limit {limit} bytes = {} KiB)",
        bytes.len(),
        limit / 1024
    );
    if gz > limit {
        bail!("dist/{file} is {gz} bytes gzipped, over the {limit}-byte budget");
    }
    Ok(())
}
