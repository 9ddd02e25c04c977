//! `cargo xtask bench`: native and in-browser performance figures beside the budgets the
//! product must meet, as one markdown document printed and written to bench/RESULTS.md.
//!
//! 1. criterion times each integrator natively on experiment 2 (20 s at Δt = 1 ms);
//! 2. `tests/bench/browser.mjs` drives headless Chromium against a bench site (dist/ plus
//!    `tests/bench/` under `/bench/`, cross-origin isolated so timers have 5 µs resolution):
//!    wasm against the plain-JS port in one page, slider-to-redraw latency on the real
//!    page, and navigation to the first drawn frame;
//! 3. every file of dist/ is measured raw and gzipped.
//!
//! Budgets are reported, not asserted: these machines are noisy, so a miss is a figure to
//! look into, not a failed build. Ratios are taken between figures of the same run.

use std::fmt::Write as _;
use std::fs;
use std::net::{Ipv4Addr, SocketAddr};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{bail, Context, Result};
use serde_json::Value;

use crate::{cmd, dist, serve, tools, Repo};

/// The integrators criterion times, in the order the table lists them.
const NATIVE: &[&str] = &["seed-euler", "semi-implicit-euler", "rk4", "dopri5"];
/// The integrators timed in the browser, wasm against the JS port.
const BROWSER: &[&str] = &["seed-euler", "rk4"];
/// Criterion's group in `crates/cart-pendulum/benches/integrators.rs`.
const GROUP: &str = "experiment2_run20s";

/// wasm `run(20)` may take at most this many times the native time.
const WASM_VS_NATIVE_MAX: f64 = 1.3;
/// wasm must be at least this many times faster than the JS port in the same page.
const WASM_VS_JS_MIN: f64 = 1.25;
/// Slider `input` to plots redrawn, p95.
const SLIDER_P95_MAX_MS: f64 = 8.0;
/// Navigation start to the first drawn frame.
const FIRST_FRAME_MAX_MS: f64 = 300.0;

/// Cross-origin isolation: without it Chromium rounds `performance.now()` to 100 µs.
const ISOLATION: &[(&str, &str)] = &[
    ("Cross-Origin-Opener-Policy", "same-origin"),
    ("Cross-Origin-Embedder-Policy", "require-corp"),
];

/// Runs the whole benchmark and writes bench/RESULTS.md.
pub fn run(repo: &Repo) -> Result<()> {
    println!("==> bench: ensure tools");
    tools::ensure(
        repo,
        tools::Needs {
            no_std_target: false,
            browser: true,
        },
    )?;
    println!("\n==> bench: dist");
    dist::run(repo)?;
    println!("\n==> bench: native (criterion)");
    let native = native(repo)?;
    println!("\n==> bench: browser (headless Chromium)");
    let browser = browser(repo)?;
    let files = shipped(&repo.dist())?;
    let machine = machine();
    let report = render(&machine, &native, &browser, &files)?;
    let out = repo.root.join("bench/RESULTS.md");
    fs::create_dir_all(out.parent().expect("bench/ has a parent"))?;
    fs::write(&out, &report).with_context(|| format!("writing {}", out.display()))?;
    println!("\n{report}");
    println!("written to {}", out.display());
    Ok(())
}

// ---- native ---------------------------------------------------------------------------

/// Criterion's figures for one integrator.
struct Native {
    name: &'static str,
    /// Median time of one 20 s run, ns.
    median_ns: f64,
    /// Grid steps per run (criterion's throughput).
    steps: f64,
}

fn target_dir(repo: &Repo) -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .map(|d| {
            if d.is_absolute() {
                d
            } else {
                repo.root.join(d)
            }
        })
        .unwrap_or_else(|| repo.root.join("target"))
}

fn native(repo: &Repo) -> Result<Vec<Native>> {
    let group = target_dir(repo).join("criterion").join(GROUP);
    // Old estimates must not stand in for a run that failed to write new ones.
    if group.exists() {
        fs::remove_dir_all(&group).with_context(|| format!("removing {}", group.display()))?;
    }
    cmd::run(
        Command::new("cargo")
            .args([
                "bench",
                "-p",
                "cart-pendulum",
                "--bench",
                "integrators",
                "--",
                "--warm-up-time",
                "1",
                "--measurement-time",
                "3",
            ])
            .current_dir(&repo.root),
    )?;
    NATIVE
        .iter()
        .map(|&name| {
            let dir = group.join(name).join("new");
            let estimates = read_json(&dir.join("estimates.json"))?;
            let benchmark = read_json(&dir.join("benchmark.json"))?;
            Ok(Native {
                name,
                median_ns: number(&estimates, "/median/point_estimate")?,
                steps: number(&benchmark, "/throughput/Elements")?,
            })
        })
        .collect()
}

fn read_json(path: &Path) -> Result<Value> {
    let text = fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    serde_json::from_str(&text).with_context(|| format!("parsing {}", path.display()))
}

fn number(v: &Value, pointer: &str) -> Result<f64> {
    v.pointer(pointer)
        .and_then(Value::as_f64)
        .with_context(|| format!("no number at {pointer}"))
}

// ---- browser --------------------------------------------------------------------------

/// Copies dist/ and tests/bench/ (as /bench/) into a staging site.
fn stage_site(repo: &Repo) -> Result<PathBuf> {
    let site = repo.root.join("target/xtask/bench-site");
    if site.exists() {
        fs::remove_dir_all(&site).with_context(|| format!("removing {}", site.display()))?;
    }
    dist::copy_tree(&repo.dist(), &site)?;
    dist::copy_tree(&repo.root.join("tests/bench"), &site.join("bench"))?;
    Ok(site)
}

fn browser(repo: &Repo) -> Result<Value> {
    let site = stage_site(repo)?;
    let server = serve::start_with_headers(
        &site,
        SocketAddr::from((Ipv4Addr::LOCALHOST, 0)),
        false,
        ISOLATION,
    )?;
    let url = format!("http://{}/", server.addr());
    println!("serving {} at {url}", site.display());
    cmd::flush_disk_writes();
    let mut c = Command::new("node");
    c.arg("tests/bench/browser.mjs")
        .arg(&url)
        .current_dir(&repo.root)
        .env("CHROMIUM", tools::CHROMIUM)
        .stdin(Stdio::null())
        .stderr(Stdio::inherit());
    let line = cmd::display(&c);
    println!("$ {line}");
    let output = c.output();
    server.stop();
    let output = output.with_context(|| format!("could not start `{line}`"))?;
    if !output.status.success() {
        bail!("`{line}` failed ({})", output.status);
    }
    let stdout = String::from_utf8_lossy(&output.stdout);
    let json = stdout
        .lines()
        .rev()
        .find(|l| l.starts_with('{'))
        .with_context(|| format!("`{line}` printed no JSON"))?;
    serde_json::from_str(json).with_context(|| format!("parsing the JSON of `{line}`"))
}

// ---- bytes shipped --------------------------------------------------------------------

/// One file of dist/: its path inside the site, raw and gzip -9 sizes.
struct Shipped {
    path: String,
    raw: u64,
    gz: u64,
}

fn shipped(dist: &Path) -> Result<Vec<Shipped>> {
    let mut files = Vec::new();
    walk(dist, dist, &mut files)?;
    files.sort_by(|a, b| a.path.cmp(&b.path));
    Ok(files)
}

fn walk(root: &Path, dir: &Path, out: &mut Vec<Shipped>) -> Result<()> {
    for entry in fs::read_dir(dir).with_context(|| format!("reading {}", dir.display()))? {
        let path = entry?.path();
        if path.is_dir() {
            walk(root, &path, out)?;
        } else {
            let bytes = fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
            let rel = path.strip_prefix(root).unwrap_or(&path);
            out.push(Shipped {
                path: rel.to_string_lossy().replace('\\', "/"),
                raw: bytes.len() as u64,
                gz: dist::gzip_len(&bytes)?,
            });
        }
    }
    Ok(())
}

// ---- the machine ----------------------------------------------------------------------

struct Machine {
    date: String,
    cpus: usize,
    cpu: String,
    rustc: String,
    node: String,
}

fn machine() -> Machine {
    let probe = |program: &str, args: &[&str]| {
        cmd::probe(Command::new(program).args(args))
            .map(|s| s.trim().to_owned())
            .unwrap_or_else(|| "unknown".into())
    };
    let cpu = fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown".into());
    Machine {
        date: probe("date", &["-u", "+%Y-%m-%d %H:%M UTC"]),
        cpus: std::thread::available_parallelism().map_or(0, |n| n.get()),
        cpu,
        rustc: probe("rustc", &["--version"]),
        node: probe("node", &["--version"]),
    }
}

// ---- the report -----------------------------------------------------------------------

fn verdict(met: bool) -> &'static str {
    if met {
        "**met**"
    } else {
        "**missed**"
    }
}

fn ms(ns: f64) -> String {
    format!("{:.3} ms", ns / 1e6)
}

fn get(v: &Value, pointer: &str) -> Result<f64> {
    number(v, pointer).with_context(|| "in the JSON of tests/bench/browser.mjs")
}

fn render(m: &Machine, native: &[Native], b: &Value, files: &[Shipped]) -> Result<String> {
    let mut s = String::new();
    let mut missed = Missed::default();
    let chromium = b
        .pointer("/chromium")
        .and_then(Value::as_str)
        .unwrap_or("?");
    let isolated = b
        .pointer("/wasm/crossOriginIsolated")
        .and_then(Value::as_bool)
        .unwrap_or(false);
    writeln!(s, "# Benchmark results")?;
    writeln!(s)?;
    writeln!(
        s,
        "Written by `cargo xtask bench` (do not edit by hand; rerun it). Budgets are \
         reported, not asserted."
    )?;
    writeln!(s)?;
    writeln!(s, "- date: {}", m.date)?;
    writeln!(s, "- machine: {} CPUs, {}", m.cpus, m.cpu)?;
    writeln!(
        s,
        "- toolchain: {}, node {}, Chromium {chromium} (headless)",
        m.rustc, m.node
    )?;
    writeln!(
        s,
        "- workload: the report's experiment 2 (`2 sin πt`), 20 s at Δt = 1 ms, \
         20 000 steps, 20 001 rows `t, x, θ, ẋ, θ̇`"
    )?;
    writeln!(s)?;

    // Native.
    writeln!(s, "## Native (criterion, median of one 20 s run)")?;
    writeln!(s)?;
    writeln!(s, "| integrator | time per run | steps per second |")?;
    writeln!(s, "|---|---:|---:|")?;
    for n in native {
        writeln!(
            s,
            "| `{}` | {} | {:.1} M |",
            n.name,
            ms(n.median_ns),
            n.steps / (n.median_ns * 1e-9) / 1e6
        )?;
    }
    writeln!(s)?;

    // wasm against JS.
    writeln!(
        s,
        "## wasm against plain JS, same page (`new Simulator(config).run(20)` vs `runPort(config)`)"
    )?;
    writeln!(s)?;
    let runs = get(b, "/wasm/results/0/wasm/runs")?;
    writeln!(
        s,
        "{runs:.0} interleaved runs of each after 50 warm-up runs; cross-origin isolated: \
         {isolated} (timer resolution {}). Budgets: wasm median ≤ {WASM_VS_NATIVE_MAX}× \
         native median; JS median / wasm median ≥ {WASM_VS_JS_MIN}.",
        if isolated {
            "5 µs"
        } else {
            "100 µs, so samples are batches of 10"
        }
    )?;
    writeln!(s)?;
    writeln!(
        s,
        "| integrator | wasm best | wasm median | JS best | JS median | max abs diff | \
         wasm / native | budget ≤ {WASM_VS_NATIVE_MAX}× | JS / wasm | budget ≥ {WASM_VS_JS_MIN}× | \
         JS / native |"
    )?;
    writeln!(s, "|---|---:|---:|---:|---:|---:|---:|---|---:|---|---:|")?;
    for (i, name) in BROWSER.iter().enumerate() {
        let r = |p: &str| get(b, &format!("/wasm/results/{i}/{p}"));
        let got = b
            .pointer(&format!("/wasm/results/{i}/integrator"))
            .and_then(Value::as_str);
        if got != Some(name) {
            bail!("browser results out of order: expected {name}, got {got:?}");
        }
        let native_ns = native
            .iter()
            .find(|n| n.name == *name)
            .map(|n| n.median_ns)
            .context("no native figure")?;
        let wasm_med = r("wasm/median")?;
        let js_med = r("port/median")?;
        let diff = r("maxAbsDiff").unwrap_or(f64::INFINITY);
        let vs_native = wasm_med * 1e6 / native_ns;
        let vs_js = js_med / wasm_med;
        missed.wasm_vs_native |= vs_native > WASM_VS_NATIVE_MAX;
        missed.wasm_vs_js |= vs_js < WASM_VS_JS_MIN;
        writeln!(
            s,
            "| `{name}` | {:.3} ms | {wasm_med:.3} ms | {:.3} ms | {js_med:.3} ms | {} | \
             {vs_native:.2}× | {} | {vs_js:.2}× | {} | {:.2}× |",
            r("wasm/best")?,
            r("port/best")?,
            if diff < 1e-9 {
                format!("{diff:.1e}")
            } else {
                format!("{diff:.1e} (port differs!)")
            },
            verdict(vs_native <= WASM_VS_NATIVE_MAX),
            verdict(vs_js >= WASM_VS_JS_MIN),
            js_med * 1e6 / native_ns,
        )?;
    }
    writeln!(s)?;

    // The page.
    writeln!(s, "## The page")?;
    writeln!(s)?;
    writeln!(s, "| figure | p50 | p95 | best | max | budget | |")?;
    writeln!(s, "|---|---:|---:|---:|---:|---|---|")?;
    let events = get(b, "/slider/events")?;
    let integrator = b
        .pointer("/slider/integrator")
        .and_then(Value::as_str)
        .unwrap_or("?");
    let row = |s: &mut String, label: &str, key: &str, budget: &str, met: Option<bool>| {
        let f = |p: &str| get(b, &format!("{key}/{p}"));
        writeln!(
            s,
            "| {label} | {:.2} ms | {:.2} ms | {:.2} ms | {:.2} ms | {budget} | {} |",
            f("p50")?,
            f("p95")?,
            f("best")?,
            f("max")?,
            met.map_or("", verdict),
        )
        .map_err(anyhow::Error::from)
    };
    let slider_p95 = get(b, "/slider/redrawn/p95")?;
    missed.slider = slider_p95 > SLIDER_P95_MAX_MS;
    row(
        &mut s,
        &format!("slider `input` → plots redrawn ({events:.0} events on `#m2`, `{integrator}`, full 20 s run)"),
        "/slider/redrawn",
        &format!("p95 ≤ {SLIDER_P95_MAX_MS} ms"),
        Some(slider_p95 <= SLIDER_P95_MAX_MS),
    )?;
    row(
        &mut s,
        "slider `input` → next animation frame (for information)",
        "/slider/nextFrame",
        "",
        None,
    )?;
    let loads = get(b, "/firstFrame/loads")?;
    let first = get(b, "/firstFrame/ms/p50")?;
    missed.first_frame = first > FIRST_FRAME_MAX_MS;
    row(
        &mut s,
        &format!(
            "navigation → first drawn frame, localhost ({loads:.0} loads, fresh context each)"
        ),
        "/firstFrame/ms",
        &format!("p50 ≤ {FIRST_FRAME_MAX_MS} ms"),
        Some(first <= FIRST_FRAME_MAX_MS),
    )?;
    writeln!(s)?;

    // Bytes.
    let requested: Vec<&str> = b
        .pointer("/firstFrame/requested")
        .and_then(Value::as_array)
        .map(|a| a.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let loaded = |path: &str| {
        let url = format!("/{path}");
        requested.iter().any(|r| {
            *r == url || (path.ends_with("index.html") && *r == url.trim_end_matches("index.html"))
        })
    };
    writeln!(s, "## Bytes shipped (dist/, gzip -9)")?;
    writeln!(s)?;
    writeln!(
        s,
        "| file | raw | gzip | loaded by `/` at start | budget | |"
    )?;
    writeln!(s, "|---|---:|---:|---|---|---|")?;
    let (mut raw, mut gz, mut start_raw, mut start_gz) = (0, 0, 0, 0);
    for f in files {
        raw += f.raw;
        gz += f.gz;
        let at_start = loaded(&f.path);
        if at_start {
            start_raw += f.raw;
            start_gz += f.gz;
        }
        let (budget, met) = if f.path == dist::WASM_FILE {
            (
                format!(
                    "≤ {} B ({} KiB) gzip",
                    dist::WASM_GZIP_LIMIT,
                    dist::WASM_GZIP_LIMIT / 1024
                ),
                verdict(f.gz <= dist::WASM_GZIP_LIMIT),
            )
        } else {
            (String::new(), "")
        };
        writeln!(
            s,
            "| `{}` | {} | {} | {} | {budget} | {met} |",
            f.path,
            f.raw,
            f.gz,
            if at_start { "yes" } else { "" }
        )?;
    }
    writeln!(
        s,
        "| loaded by `/` at start | {start_raw} | {start_gz} | | | |"
    )?;
    writeln!(s, "| all of dist/ | {raw} | {gz} | | | |")?;
    writeln!(s)?;
    s.push_str(NOTES);
    let mut misses = Vec::new();
    if missed.wasm_vs_native {
        misses.push(WHY_WASM_VS_NATIVE);
    }
    if missed.wasm_vs_js {
        misses.push(WHY_WASM_VS_JS);
    }
    if missed.slider {
        misses.push(WHY_SLIDER);
    }
    if missed.first_frame {
        misses.push(WHY_FIRST_FRAME);
    }
    if !misses.is_empty() {
        s.push_str(WHY_HEADER);
        for why in misses {
            s.push_str(why);
        }
    }
    Ok(s)
}

/// Which budgets this run missed, so the notes explain only those.
#[derive(Default)]
struct Missed {
    wasm_vs_native: bool,
    wasm_vs_js: bool,
    slider: bool,
    first_frame: bool,
}

/// How to read the figures; kept true for any run, so it says nothing a rerun could falsify.
const NOTES: &str = "## Notes

- Native: criterion (`cargo bench -p cart-pendulum --bench integrators`, 1 s warm-up, 3 s
  measurement), rows written into a caller's buffer as the binding does. Steps per second
  is 20 000 grid steps over the median time; for `dopri5` the steps are output samples
  (its own steps are adaptive).
- wasm: `new Simulator(config).run(20)` includes validating the config, the run, the
  force column, framing the scene and copying the rows out to a new `Float64Array`; the
  JS port (`tests/bench/port.mjs`) returns the same array, checked to agree within 1e-9.
  The two are interleaved in one page, alternating which goes first.
- Slider: each `input` event is dispatched on `#m2` of the real page; the time runs until
  a microtask queued after the plots' `setData` (uPlot paints in a microtask, so this
  follows its paint). The next animation frame is shown for information. One event per
  two frames, as a dragged slider delivers at most one per frame.
- First frame: the page marks `cart-pendulum:first-frame` after drawing the first scene;
  its `startTime` counts from the navigation's start.
- The bench site is served cross-origin isolated (COOP/COEP), which the product's server
  does not send; it only refines the timers.
";

const WHY_HEADER: &str = "
## Missed budgets: where the time goes

From profiling this build on the 2-CPU machine above (Chromium's sampling profiler through
CDP, 50 µs interval; `tests/bench/` page and the real page). Shown only for budgets this run
missed.
";

const WHY_WASM_VS_NATIVE: &str = "
- **wasm vs native.** Natively criterion times only `Config::write_rows` into a reused
  buffer. `Simulator.run` also validates the config, frames the scene and copies the 800 KB
  of rows out to a new `Float64Array` (`__wbg_new_from_slice`: 0.1–0.4 ms, almost all of it
  the page faults of a fresh 800 KB buffer, as `new Float64Array(n)` filled in JS costs the
  same); the force column is computed only when asked for. The stepping itself runs about
  1.2× (seed-euler) to 1.4× (rk4) slower than native: `libm`'s `sin`, `cos` and `rem_pio2`
  compiled to wasm are about half of the wasm time (one `sincos` per evaluation since
  the physics crate stopped computing sin θ three times). wasm-opt `-O3` instead of `-Oz`
  gained under 5 % (within noise), so it was not changed. The owned copy is the API's
  contract (the page keeps the rows while the next run starts); the trig floor is `libm`,
  kept for bit-identical native and wasm results.
";

const WHY_WASM_VS_JS: &str = "
- **wasm vs the JS port.** The port's hot loop is monomorphic float code that V8's
  optimising compiler turns into machine code close to LLVM's, and its `Math.sin`/`Math.cos`
  are V8's natively compiled fdlibm, while wasm runs `libm`'s (also fdlibm-derived) trig as
  wasm. The `JS / native` column is the headroom: wasm, which also pays the copy-out and the
  force column, meets 1.25× only if `wasm / native` ≤ `JS / native` ÷ 1.25. Importing
  `Math.sin`/`Math.cos` into the wasm would close much of the gap but would give up the
  bit-identical native and wasm results the physics crate guarantees.
";

const WHY_SLIDER: &str = "
- **Slider to redraw.** Two changes brought this from p95 ~41 ms to the budget's edge:
  the plots draw data thinned to their width (first, last, smallest and largest sample per
  pixel column) instead of all 20 001 points, and the teaching instruments (energies,
  reversals, the reference-run deviation, four more plots) are analysed and redrawn in the
  next animation frame, once per frame however fast the slider moves. What an event still
  costs: the wasm run (~2.2 ms for rk4, of which the 800 KB copy-out is a few tenths),
  the time plots' thinning and paint (~2 ms), the scene, and garbage collection of the
  run's typed arrays, which is what lands some events past 8 ms on this 2-core machine.
  The instruments follow within the next frame (the `next animation frame` row).
";

const WHY_FIRST_FRAME: &str = "
- **First frame.** `index.html` preloads every module and the wasm, and `boot.js` starts the
  wasm compile before the other modules run (p50 was ~520 ms, on a busier machine, before
  the preloads). Marks in the page put the rest at: ~130–170 ms until the modules have run
  (uPlot's 145 KB among them), 20–40 ms more for the compile, ~20 ms each to build the time
  plots and the instrument plots, and ~40 ms for the first run and its drawing. Building
  the instrument plots after the first frame would take off about 20 ms; not done yet.
";
