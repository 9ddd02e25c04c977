//! Static file server for dist/, with the headers the page ships with in
//! production, so CSP and MIME mistakes show up in `serve` and in e2e tests.

use std::fs::{self, File};
use std::io;
use std::net::SocketAddr;
use std::path::{Component, Path, PathBuf};
use std::sync::Arc;
use std::thread::{self, JoinHandle};

use anyhow::{anyhow, Context, Result};
use tiny_http::{Header, Method, Request, Response, ResponseBox, Server};

/// The policy the deployed page must live under: no inline script or style,
/// and wasm compiled only through `WebAssembly.instantiateStreaming` and friends.
pub const CSP: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

/// Chromium opens several connections at once; a few workers keep one slow file from stalling others.
const WORKERS: usize = 4;

/// A server answering on background threads.
pub struct Running {
    addr: SocketAddr,
    server: Arc<Server>,
    workers: Vec<JoinHandle<()>>,
}

impl Running {
    /// The bound address; with port 0 this carries the port the OS chose.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// Blocks for as long as the server runs (until the process is interrupted).
    pub fn wait(self) {
        for worker in self.workers {
            let _ = worker.join();
        }
    }

    /// Stops the workers and waits for them.
    pub fn stop(self) {
        // Each unblock releases exactly one worker from `recv`.
        for _ in &self.workers {
            self.server.unblock();
        }
        self.wait();
    }
}

/// Binds `addr` and serves files under `root` on background threads.
pub fn start(root: &Path, addr: SocketAddr, log: bool) -> Result<Running> {
    start_with_headers(root, addr, log, &[])
}

/// [`start`], with `extra` headers on every response (the bench site's cross-origin
/// isolation, which gives the page fine-grained timers).
pub fn start_with_headers(
    root: &Path,
    addr: SocketAddr,
    log: bool,
    extra: &'static [(&'static str, &'static str)],
) -> Result<Running> {
    let root = root
        .canonicalize()
        .with_context(|| format!("{} does not exist", root.display()))?;
    let server = Server::http(addr).map_err(|e| anyhow!("cannot listen on {addr}: {e}"))?;
    let addr = server
        .server_addr()
        .to_ip()
        .context("server is not on an IP socket")?;
    let server = Arc::new(server);
    let root = Arc::new(root);
    let workers = (0..WORKERS)
        .map(|_| {
            let server = Arc::clone(&server);
            let root = Arc::clone(&root);
            thread::spawn(move || {
                while let Ok(request) = server.recv() {
                    handle(&root, request, log, extra);
                }
            })
        })
        .collect();
    Ok(Running {
        addr,
        server,
        workers,
    })
}

fn handle(root: &Path, request: Request, log: bool, extra: &[(&str, &str)]) {
    let (status, response) = match request.method() {
        Method::Get | Method::Head => respond(root, request.url()),
        _ => plain(405, "405 Method Not Allowed\n"),
    };
    if log {
        println!("{} {} -> {status}", request.method(), request.url());
    }
    let mut response = response
        .with_header(header("Content-Security-Policy", CSP))
        .with_header(header("X-Content-Type-Options", "nosniff"))
        // Always revalidate, so a rebuilt dist/ is what the next reload sees.
        .with_header(header("Cache-Control", "no-cache"));
    for (name, value) in extra {
        response.add_header(header(name, value));
    }
    // A client that hung up is not our error.
    let _ = request.respond(response);
}

fn header(name: &str, value: &str) -> Header {
    Header::from_bytes(name, value).expect("static header is valid")
}

fn plain(status: u16, body: &str) -> (u16, ResponseBox) {
    let response = Response::from_string(body)
        .with_status_code(status)
        .with_header(header("Content-Type", "text/plain; charset=utf-8"));
    (status, response.boxed())
}

/// What a request path maps to.
#[derive(Debug, PartialEq)]
enum Resolved {
    File(PathBuf),
    /// A directory asked for without its trailing slash: relative links need the slash.
    Redirect(String),
    NotFound,
    Forbidden,
    BadRequest,
}

fn respond(root: &Path, url: &str) -> (u16, ResponseBox) {
    match resolve(root, url) {
        Resolved::File(path) => match File::open(&path) {
            Ok(file) => {
                let response = Response::from_file(file)
                    .with_header(header("Content-Type", content_type(&path)));
                (200, response.boxed())
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => plain(404, "404 Not Found\n"),
            Err(_) => plain(403, "403 Forbidden\n"),
        },
        Resolved::Redirect(location) => {
            let (status, response) = plain(301, "301 Moved Permanently\n");
            (
                status,
                response.with_header(header("Location", &location)).boxed(),
            )
        }
        Resolved::NotFound => plain(404, "404 Not Found\n"),
        Resolved::Forbidden => plain(403, "403 Forbidden\n"),
        Resolved::BadRequest => plain(400, "400 Bad Request\n"),
    }
}

fn resolve(root: &Path, url: &str) -> Resolved {
    let path = url.split(['?', '#']).next().unwrap_or("");
    if !path.starts_with('/') {
        return Resolved::BadRequest;
    }
    let Some(decoded) = percent_decode(path) else {
        return Resolved::BadRequest;
    };
    let mut file = root.to_path_buf();
    for segment in decoded.split('/') {
        match segment {
            "" | "." => {}
            // Refused outright rather than normalised: no legitimate link contains it.
            ".." => return Resolved::Forbidden,
            s if s.contains(['\\', '\0']) => return Resolved::Forbidden,
            s => {
                // A segment such as "C:" must not turn into a new root.
                if !Path::new(s)
                    .components()
                    .all(|c| matches!(c, Component::Normal(_)))
                {
                    return Resolved::Forbidden;
                }
                file.push(s);
            }
        }
    }
    if file.is_dir() {
        if !decoded.ends_with('/') {
            return Resolved::Redirect(format!("{path}/"));
        }
        file.push("index.html");
    }
    // A symlink inside dist/ must not lead outside it.
    match fs::canonicalize(&file) {
        Ok(real) if !real.starts_with(root) => Resolved::Forbidden,
        Ok(real) if real.is_file() => Resolved::File(real),
        _ => Resolved::NotFound,
    }
}

/// Decodes `%XX` escapes; `None` for a malformed escape or non-UTF-8 result.
fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// MIME type by extension; wasm must be `application/wasm` for streaming compilation.
fn content_type(path: &Path) -> &'static str {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .unwrap_or_default();
    match ext.as_str() {
        "html" | "htm" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "wasm" => "application/wasm",
        "json" | "map" => "application/json",
        "svg" => "image/svg+xml",
        "png" => "image/png",
        "gif" => "image/gif",
        "jpg" | "jpeg" => "image/jpeg",
        "webp" => "image/webp",
        "ico" => "image/x-icon",
        "txt" => "text/plain; charset=utf-8",
        "csv" => "text/csv; charset=utf-8",
        "woff2" => "font/woff2",
        _ => "application/octet-stream",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn site() -> PathBuf {
        let dir = std::env::temp_dir().join(format!("xtask-serve-test-{}", std::process::id()));
        fs::create_dir_all(dir.join("pkg")).unwrap();
        fs::write(dir.join("index.html"), "<!doctype html>").unwrap();
        fs::write(dir.join("pkg/a b.wasm"), b"\0asm").unwrap();
        dir.canonicalize().unwrap()
    }

    #[test]
    fn resolves_files_index_and_refusals() {
        let root = site();
        assert_eq!(resolve(&root, "/"), Resolved::File(root.join("index.html")));
        assert_eq!(
            resolve(&root, "/index.html?x=1#y"),
            Resolved::File(root.join("index.html"))
        );
        assert_eq!(
            resolve(&root, "/pkg/a%20b.wasm"),
            Resolved::File(root.join("pkg/a b.wasm"))
        );
        assert_eq!(resolve(&root, "/pkg"), Resolved::Redirect("/pkg/".into()));
        assert_eq!(resolve(&root, "/missing.js"), Resolved::NotFound);
        assert_eq!(resolve(&root, "/pkg/"), Resolved::NotFound);
        assert_eq!(resolve(&root, "/../etc/passwd"), Resolved::Forbidden);
        assert_eq!(
            resolve(&root, "/pkg/%2e%2e/%2e%2e/etc/passwd"),
            Resolved::Forbidden
        );
        assert_eq!(resolve(&root, "/..%5c..%5cetc"), Resolved::Forbidden);
        assert_eq!(resolve(&root, "/%zz"), Resolved::BadRequest);
        assert_eq!(resolve(&root, "relative"), Resolved::BadRequest);
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn wasm_and_scripts_get_their_mime_types() {
        assert_eq!(content_type(Path::new("x/y_bg.wasm")), "application/wasm");
        assert_eq!(
            content_type(Path::new("m.MJS")),
            "text/javascript; charset=utf-8"
        );
        assert_eq!(content_type(Path::new("i.svg")), "image/svg+xml");
        assert_eq!(content_type(Path::new("noext")), "application/octet-stream");
    }
}
