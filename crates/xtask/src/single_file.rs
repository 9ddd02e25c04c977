//! `dist/cart-pendulum.html`: the whole page in one file that works from `file://` with
//! no server and no network.
//!
//! Module scripts and `fetch` need an origin, so esbuild bundles the page's modules into
//! one classic script, wasm included (`single-file/bundle.mjs` says how); this file puts
//! that script, the stylesheets and the icon inline into the site's index.html.

use std::fs;
use std::path::Path;
use std::process::Command;

use anyhow::{bail, Context, Result};
use base64::engine::general_purpose::STANDARD as BASE64;
use base64::Engine as _;

use crate::{cmd, Repo};

/// esbuild's build script for the single file, relative to the repository.
const BUNDLE_SCRIPT: &str = "crates/xtask/single-file/bundle.mjs";

/// Builds the single file's HTML from the built site in `site` (index.html, its modules,
/// pkg/, pkg-gif/, vendor/); `scratch` holds the bundle on its way into the HTML.
pub fn build(repo: &Repo, site: &Path, scratch: &Path) -> Result<String> {
    let index = read(&site.join("index.html"))?;
    let entry = module_script(&index)?;
    fs::create_dir_all(scratch).with_context(|| format!("creating {}", scratch.display()))?;
    let bundle_path = scratch.join("cart-pendulum.js");
    cmd::run(
        Command::new("node")
            .arg(repo.root.join(BUNDLE_SCRIPT))
            .arg(site)
            .arg(entry)
            .arg(&bundle_path)
            .current_dir(&repo.root),
    )?;
    let bundle = read(&bundle_path)?;

    let mut html = String::with_capacity(index.len() + bundle.len());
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
            // Everything these load is in the bundle.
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
            let path = site.join(href);
            let svg = fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
            html.push_str(&format!(
                "  <link rel=\"icon\" href=\"data:image/svg+xml;base64,{}\" type=\"image/svg+xml\">\n",
                BASE64.encode(svg)
            ));
            continue;
        }
        if trimmed == "</body>" {
            // At the end of the body, like a deferred module script: the DOM is there.
            html.push_str(&format!(
                "<script>\n// The page's modules, bundled by esbuild (cargo xtask dist).\n{}\n</script>\n",
                script_safe(&bundle)
            ));
        }
        html.push_str(line);
        html.push('\n');
    }
    if !html.contains("<script>") {
        bail!("index.html has no </body> line to put the inline script before");
    }
    Ok(html)
}

fn read(path: &Path) -> Result<String> {
    fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))
}

/// The `src` of index.html's one `<script type="module">`, the bundle's entry.
fn module_script(index: &str) -> Result<&str> {
    let found: Vec<&str> = index
        .lines()
        .filter_map(|l| attr(l.trim(), "<script type=\"module\"", "src"))
        .collect();
    match found[..] {
        [one] => Ok(one),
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

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn the_entry_is_the_one_module_script() {
        let index = "<head>\n  <script type=\"module\" src=\"app.js\"></script>\n</head>\n";
        assert_eq!(module_script(index).unwrap(), "app.js");
        assert!(module_script("<head></head>").is_err());
        let two = format!("{index}<script type=\"module\" src=\"b.js\"></script>\n");
        assert!(module_script(&two).is_err());
    }

    #[test]
    fn inline_script_cannot_end_early() {
        assert_eq!(script_safe("'</script>'"), "'<\\/script>'");
    }
}
