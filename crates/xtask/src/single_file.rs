//! `dist/cart-pendulum.html`: the whole page in one file that works from `file://` with
//! no server and no network.
//!
//! The page's ES modules cannot load from `file://` (module scripts and `fetch` need an
//! origin), so this turns them into classic script: every module the page imports is
//! wrapped in its own function scope (no name clashes), its `export`s become the returned
//! object, and its `import`s become `const` bindings from the modules before it. Two
//! imports are special: the simulator's glue comes from a `--target no-modules` build (the
//! global `wasm_bindgen`, initialised from base64-inlined wasm) and uPlot from its IIFE
//! build (the global `uPlot`). The GIF encoder runs on the main thread here, in chunks
//! (`single-file-gif.js`), since a worker cannot load from `file://`.
//!
//! The supported module syntax is what the page uses, checked rather than guessed: imports
//! at the top of a line, `export` before a declaration or as `export { a, b as c }`.
//! Anything else (a dynamic `import()`, `export *`, a bare specifier) fails the build with
//! a message, so the single file never ships half-converted.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

/// Site path of the simulator's ES-module glue; replaced by the no-modules build.
const MAIN_GLUE: &str = "pkg/cart_pendulum_wasm.js";
/// Site path of uPlot's ES module; replaced by its IIFE build's global `uPlot`.
const UPLOT_ESM: &str = "vendor/uPlot.esm.js";
/// Site path of the GIF encoder's wasm.
const GIF_WASM: &str = "pkg-gif/cart_pendulum_gif_bg.wasm";

/// The main-thread stand-in for `gif-worker.js`, bundled as one more module.
const GIF_SHIM: &str = include_str!("single-file-gif.js");
/// Virtual site path of [`GIF_SHIM`], so its relative imports resolve like a page module's.
const GIF_SHIM_PATH: &str = "single-file-gif.js";

/// What the single file is made of.
pub struct Inputs<'a> {
    /// The built site (index.html, modules, pkg-gif/, vendor/).
    pub site: &'a Path,
    /// uPlot's IIFE build (defines the global `uPlot`).
    pub uplot_iife: &'a Path,
    /// The `--target no-modules` glue of the simulator (defines the global `wasm_bindgen`).
    pub no_modules_glue: &'a Path,
    /// The wasm the no-modules glue goes with.
    pub no_modules_wasm: &'a Path,
}

/// Builds the single file's HTML from the site's index.html.
pub fn build(inputs: &Inputs) -> Result<String> {
    let site = inputs.site;
    let index = read(&site.join("index.html"))?;

    let main_wasm = fs::read(inputs.no_modules_wasm)
        .with_context(|| format!("reading {}", inputs.no_modules_wasm.display()))?;
    let gif_wasm = fs::read(site.join(GIF_WASM))
        .with_context(|| format!("reading {}", site.join(GIF_WASM).display()))?;

    let entry = module_script(&index)?;
    let mut bundle = Bundle::new(site);
    bundle.add_source(GIF_SHIM_PATH, GIF_SHIM.to_owned())?;
    bundle.add(&entry)?;

    let prelude = format!(
        "// Inlined by `cargo xtask dist`: the wasm modules as base64.\n\
         const __cartPendulumWasm = {{ main: \"{}\", gif: \"{}\" }};\n\
         function __cartPendulumBytes(name) {{\n  \
           return Uint8Array.from(atob(__cartPendulumWasm[name]), (c) => c.charCodeAt(0));\n\
         }}\n",
        base64(&main_wasm),
        base64(&gif_wasm)
    );
    let scripts = [
        ("uPlot (IIFE build)", read(inputs.uplot_iife)?),
        (
            "cart_pendulum_wasm (wasm-bindgen --target no-modules)",
            read(inputs.no_modules_glue)?,
        ),
        ("inlined wasm", prelude),
        ("the page's modules as classic script", bundle.finish()),
    ];
    let mut tail = String::new();
    for (what, code) in scripts {
        tail.push_str(&format!(
            "<script>\n// {what}\n{}\n</script>\n",
            script_safe(&code)
        ));
    }

    let mut html = String::with_capacity(index.len() + tail.len());
    for line in index.lines() {
        let trimmed = line.trim();
        if trimmed.starts_with("<meta http-equiv=\"Content-Security-Policy\"") {
            // The server's CSP forbids inline script, which is all this file is; opened
            // from disk there is no server and nothing remote to guard against.
            continue;
        }
        if trimmed.starts_with("<script type=\"module\"")
            || trimmed.starts_with("<link rel=\"modulepreload\"")
            || trimmed.starts_with("<link rel=\"preload\"")
        {
            // Everything these load is inlined below.
            continue;
        }
        if let Some(href) = attr(trimmed, "<link rel=\"stylesheet\"", "href") {
            let css = read(&site.join(href))?;
            html.push_str(&format!(
                "  <style>\n{}\n  </style>\n",
                css.replace("</style", "<\\/style")
            ));
            continue;
        }
        if let Some(href) = attr(trimmed, "<link rel=\"icon\"", "href") {
            let svg = fs::read(site.join(href))
                .with_context(|| format!("reading {}", site.join(href).display()))?;
            html.push_str(&format!(
                "  <link rel=\"icon\" href=\"data:image/svg+xml;base64,{}\" type=\"image/svg+xml\">\n",
                base64(&svg)
            ));
            continue;
        }
        if trimmed == "</body>" {
            html.push_str(&tail);
        }
        html.push_str(line);
        html.push('\n');
    }
    if !html.contains("<script>") {
        bail!("index.html has no </body> line to put the inline scripts before");
    }
    Ok(html)
}

fn read(path: &Path) -> Result<String> {
    fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))
}

/// The `src` of index.html's one `<script type="module">`.
fn module_script(index: &str) -> Result<String> {
    let found: Vec<&str> = index
        .lines()
        .filter_map(|l| attr(l.trim(), "<script type=\"module\"", "src"))
        .collect();
    match found[..] {
        [one] => Ok(one.to_owned()),
        _ => bail!(
            "index.html must load exactly one <script type=\"module\" src=…>, found {found:?}"
        ),
    }
}

/// The value of `name="…"` in a tag line that starts with `prefix`.
fn attr<'a>(line: &'a str, prefix: &str, name: &str) -> Option<&'a str> {
    if !line.starts_with(prefix) {
        return None;
    }
    let start = line.find(&format!(" {name}=\""))? + name.len() + 3;
    let len = line[start..].find('"')?;
    Some(&line[start..start + len])
}

/// Inline code must not close its own `<script>` element early.
fn script_safe(code: &str) -> String {
    code.replace("</script", "<\\/script")
}

/// Standard base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = u32::from(b[0]) << 16 | u32::from(b[1]) << 8 | u32::from(b[2]);
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(char::from(ABC[(n >> (18 - 6 * i) & 63) as usize]));
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// One `import … from '…'` statement.
#[derive(Debug, PartialEq)]
struct Import {
    default: Option<String>,
    namespace: Option<String>,
    /// `(imported, local)`.
    names: Vec<(String, String)>,
    spec: String,
}

/// One module after conversion.
#[derive(Debug, Default, PartialEq)]
struct Module {
    imports: Vec<Import>,
    /// `(exported, local)`.
    exports: Vec<(String, String)>,
    body: String,
}

/// The modules in dependency order, each converted once.
struct Bundle<'a> {
    site: &'a Path,
    /// Site path → module variable, for modules done or in progress.
    ids: BTreeMap<String, String>,
    out: String,
}

impl<'a> Bundle<'a> {
    fn new(site: &'a Path) -> Self {
        Bundle {
            site,
            ids: BTreeMap::new(),
            out: String::from("(() => {\n'use strict';\n"),
        }
    }

    fn finish(mut self) -> String {
        self.out.push_str("})();\n");
        self.out
    }

    /// Adds the module at site path `path` (and, first, what it imports).
    fn add(&mut self, path: &str) -> Result<String> {
        if let Some(id) = self.ids.get(path) {
            return Ok(id.clone());
        }
        let file: PathBuf = self.site.join(path);
        let source = read(&file)?;
        self.add_source(path, source)
    }

    fn add_source(&mut self, path: &str, source: String) -> Result<String> {
        let id = format!(
            "__module_{}",
            path.chars()
                .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
                .collect::<String>()
        );
        self.ids.insert(path.to_owned(), id.clone());
        let module = convert(&source).with_context(|| format!("converting {path}"))?;
        let mut bindings = String::new();
        for import in &module.imports {
            let target = resolve(path, &import.spec)
                .with_context(|| format!("{path}: import of '{}'", import.spec))?;
            let source = match target.as_str() {
                MAIN_GLUE => {
                    // The no-modules glue's global is callable (init) and carries the exports.
                    if import.default.is_some() || import.namespace.is_some() {
                        if let Some(local) = &import.default {
                            bindings.push_str(&format!(
                                "const {local} = () => wasm_bindgen({{ module_or_path: __cartPendulumBytes('main') }});\n"
                            ));
                        }
                        if let Some(ns) = &import.namespace {
                            bindings.push_str(&format!("const {ns} = wasm_bindgen;\n"));
                        }
                    }
                    "wasm_bindgen".to_owned()
                }
                UPLOT_ESM => {
                    if let Some(local) = &import.default {
                        // `globalThis.`, so a local also named uPlot is not read before it is set.
                        bindings.push_str(&format!("const {local} = globalThis.uPlot;\n"));
                    }
                    if !import.names.is_empty() || import.namespace.is_some() {
                        bail!(
                            "{path}: only uPlot's default export is available in the single file"
                        );
                    }
                    continue;
                }
                _ => {
                    if self
                        .ids
                        .get(&target)
                        .is_some_and(|id| !self.out.contains(&format!("const {id} =")))
                    {
                        bail!("{path}: circular import of {target}");
                    }
                    let dep = self.add(&target)?;
                    if let Some(local) = &import.default {
                        bindings.push_str(&format!("const {local} = {dep}.default;\n"));
                    }
                    if let Some(ns) = &import.namespace {
                        bindings.push_str(&format!("const {ns} = {dep};\n"));
                    }
                    dep
                }
            };
            if !import.names.is_empty() {
                let list: Vec<String> = import
                    .names
                    .iter()
                    .map(|(name, local)| {
                        if name == local {
                            name.clone()
                        } else {
                            format!("{name}: {local}")
                        }
                    })
                    .collect();
                bindings.push_str(&format!("const {{ {} }} = {source};\n", list.join(", ")));
            }
        }
        let exports: Vec<String> = module
            .exports
            .iter()
            .map(|(name, local)| format!("{name}: {local}"))
            .collect();
        self.out.push_str(&format!(
            "// ---- {path}\nconst {id} = (() => {{\n{bindings}{}\nreturn {{ {} }};\n}})();\n",
            module.body,
            exports.join(", ")
        ));
        Ok(id)
    }
}

/// The site path `spec` names, relative to the module at site path `from`.
fn resolve(from: &str, spec: &str) -> Result<String> {
    if !(spec.starts_with("./") || spec.starts_with("../")) {
        bail!("only relative imports can be inlined, not '{spec}'");
    }
    let mut parts: Vec<&str> = from.split('/').collect();
    parts.pop();
    for segment in spec.split('/') {
        match segment {
            "." => {}
            ".." => {
                if parts.pop().is_none() {
                    bail!("'{spec}' leaves the site");
                }
            }
            s => parts.push(s),
        }
    }
    Ok(parts.join("/"))
}

/// Splits a module into its imports, its exports and the body without them.
fn convert(source: &str) -> Result<Module> {
    if source.contains("import(") {
        bail!("a dynamic import() cannot be inlined; import statically or load it elsewhere");
    }
    let source = source.replace("import.meta.url", "document.baseURI");
    if source.contains("import.meta") {
        bail!("import.meta (other than import.meta.url) cannot be inlined");
    }
    let mut module = Module::default();
    let mut lines = source.lines();
    while let Some(line) = lines.next() {
        if line.starts_with("import ") || line == "import" {
            let mut stmt = line.to_owned();
            while !stmt.trim_end().ends_with(';') {
                let Some(next) = lines.next() else {
                    bail!("unterminated import: {stmt}");
                };
                stmt.push(' ');
                stmt.push_str(next);
            }
            module.imports.push(parse_import(&stmt)?);
            // Keep line numbers roughly aligned for error messages.
            module.body.push('\n');
        } else if let Some(rest) = line.strip_prefix("export ") {
            if rest.starts_with('{') {
                let mut stmt = rest.to_owned();
                while !stmt.contains('}') {
                    let Some(next) = lines.next() else {
                        bail!("unterminated export: {stmt}");
                    };
                    stmt.push(' ');
                    stmt.push_str(next);
                }
                let (inside, after) = stmt[1..].split_once('}').unwrap_or_default();
                if after.contains("from") {
                    bail!("re-exports (`export … from`) cannot be inlined: {stmt}");
                }
                for item in inside.split(',').map(str::trim).filter(|s| !s.is_empty()) {
                    let (local, name) = item.split_once(" as ").unwrap_or((item, item));
                    module
                        .exports
                        .push((name.trim().to_owned(), local.trim().to_owned()));
                }
                module.body.push('\n');
            } else if let Some(decl) = rest.strip_prefix("default ") {
                let named = ["async function ", "function ", "class "]
                    .iter()
                    .find_map(|kw| decl.strip_prefix(kw))
                    .map(|after| identifier(after.trim_start_matches('*').trim_start()));
                match named {
                    Some(name) if !name.is_empty() => {
                        module.exports.push(("default".into(), name.to_owned()));
                        module.body.push_str(decl);
                    }
                    _ => {
                        module.exports.push(("default".into(), "__default".into()));
                        module.body.push_str("const __default = ");
                        module.body.push_str(decl);
                    }
                }
                module.body.push('\n');
            } else {
                let name = [
                    "async function ",
                    "function ",
                    "class ",
                    "const ",
                    "let ",
                    "var ",
                ]
                .iter()
                .find_map(|kw| rest.strip_prefix(kw))
                .map(|after| identifier(after.trim_start_matches('*').trim_start()))
                .filter(|name| !name.is_empty());
                let Some(name) = name else {
                    bail!("unsupported export: {line}");
                };
                module.exports.push((name.to_owned(), name.to_owned()));
                module.body.push_str(rest);
                module.body.push('\n');
            }
        } else {
            module.body.push_str(line);
            module.body.push('\n');
        }
    }
    Ok(module)
}

/// The identifier at the start of `s`.
fn identifier(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == '$'))
        .unwrap_or(s.len());
    &s[..end]
}

fn parse_import(stmt: &str) -> Result<Import> {
    let stmt = stmt.trim().trim_end_matches(';').trim();
    let rest = stmt.strip_prefix("import").unwrap_or(stmt).trim();
    let quoted = |s: &str| -> Option<String> {
        let s = s.trim();
        let q = s.chars().next().filter(|c| *c == '\'' || *c == '"')?;
        s.strip_prefix(q)?.strip_suffix(q).map(str::to_owned)
    };
    let (clause, spec) = match rest.rsplit_once(" from ") {
        Some((clause, spec)) => (clause.trim(), spec),
        None => ("", rest),
    };
    let Some(spec) = quoted(spec) else {
        bail!("cannot read the module name in: {stmt}");
    };
    let mut import = Import {
        default: None,
        namespace: None,
        names: Vec::new(),
        spec,
    };
    let (head, braces) = match clause.split_once('{') {
        Some((head, tail)) => {
            let Some((inside, after)) = tail.split_once('}') else {
                bail!("unbalanced braces in: {stmt}");
            };
            if !after.trim().is_empty() {
                bail!("unsupported import: {stmt}");
            }
            (head, Some(inside))
        }
        None => (clause, None),
    };
    for part in head.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        if let Some(ns) = part.strip_prefix("* as ") {
            import.namespace = Some(ns.trim().to_owned());
        } else if identifier(part) == part {
            import.default = Some(part.to_owned());
        } else {
            bail!("unsupported import: {stmt}");
        }
    }
    for item in braces
        .unwrap_or_default()
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
    {
        let (name, local) = item.split_once(" as ").unwrap_or((item, item));
        import
            .names
            .push((name.trim().to_owned(), local.trim().to_owned()));
    }
    Ok(import)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_the_rfc_examples() {
        for (raw, want) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(raw.as_bytes()), want);
        }
    }

    #[test]
    fn imports_of_every_supported_shape() {
        let i = parse_import("import init, { Simulator, limits as l } from './pkg/x.js';").unwrap();
        assert_eq!(i.default.as_deref(), Some("init"));
        assert_eq!(
            i.names,
            [
                ("Simulator".to_owned(), "Simulator".to_owned()),
                ("limits".to_owned(), "l".to_owned())
            ]
        );
        assert_eq!(i.spec, "./pkg/x.js");
        let i = parse_import("import * as ns from \"../a.js\"").unwrap();
        assert_eq!(i.namespace.as_deref(), Some("ns"));
        let i = parse_import("import './side.js';").unwrap();
        assert_eq!(
            (i.default, i.names.len(), i.spec.as_str()),
            (None, 0, "./side.js")
        );
    }

    #[test]
    fn modules_lose_their_import_and_export_syntax() {
        let m = convert(
            "import {\n  a,\n  b,\n} from './a.js';\nexport const X = 1;\nexport async function go() {}\n\
             export class K {}\nfunction f() {}\nexport { f, f as g };\nexport default go;\n",
        )
        .unwrap();
        assert_eq!(m.imports.len(), 1);
        assert_eq!(m.imports[0].names.len(), 2);
        let names: Vec<&str> = m.exports.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["X", "go", "K", "f", "g", "default"]);
        assert!(!m.body.contains("export"), "{}", m.body);
        assert!(!m.body.contains("import"), "{}", m.body);
        assert!(m.body.contains("const __default = go;"));
        assert!(convert("const m = await import('./x.js');").is_err());
        assert!(convert("export * from './x.js';").is_err());
    }

    #[test]
    fn specifiers_resolve_inside_the_site() {
        assert_eq!(resolve("app.js", "./pkg/x.js").unwrap(), "pkg/x.js");
        assert_eq!(resolve("a/b.js", "../c.js").unwrap(), "c.js");
        assert!(resolve("app.js", "../../x.js").is_err());
        assert!(resolve("app.js", "uplot").is_err());
    }

    #[test]
    fn tag_attributes() {
        assert_eq!(
            attr(
                "<link rel=\"stylesheet\" href=\"style.css\">",
                "<link rel=\"stylesheet\"",
                "href"
            ),
            Some("style.css")
        );
        assert_eq!(
            attr(
                "<link rel=\"icon\" href=\"f.svg\">",
                "<link rel=\"stylesheet\"",
                "href"
            ),
            None
        );
    }
}
