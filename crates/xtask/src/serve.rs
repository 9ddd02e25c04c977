//! Static file server for dist/, with the headers the page ships with in
//! production, so CSP and MIME mistakes show up in `serve` and in e2e tests.

use std::fs;
use std::io::{self, BufRead, BufReader, Write};
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread::{self, JoinHandle};
use std::time::Duration;

use anyhow::{Context, Result};

/// The policy the deployed page must live under: no inline script or style,
/// and wasm compiled only through `WebAssembly.instantiateStreaming` and friends.
pub const CSP: &str = "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; style-src 'self'";

/// A server answering on background threads.
///
/// Written on std rather than tiny_http: tiny_http 0.12's task pool can leave a new
/// connection's task queued behind long-lived keep-alive connections, and Chromium's
/// first page load then hung for over 90 s with requests unread in the socket (seen here
/// with `ss`). Here every connection gets its own thread and carries one request
/// (`Connection: close`), which costs nothing on localhost.
pub struct Running {
    addr: SocketAddr,
    stopping: Arc<AtomicBool>,
    acceptor: JoinHandle<()>,
}

impl Running {
    /// The bound address; with port 0 this carries the port the OS chose.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// Blocks for as long as the server runs (until the process is interrupted).
    pub fn wait(self) {
        let _ = self.acceptor.join();
    }

    /// Stops accepting and waits for the acceptor to finish.
    pub fn stop(self) {
        self.stopping.store(true, Ordering::SeqCst);
        // `accept` only returns on a connection: make one so it sees the flag.
        let _ = TcpStream::connect(self.addr);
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
    let listener = TcpListener::bind(addr).with_context(|| format!("cannot listen on {addr}"))?;
    let addr = listener.local_addr().context("reading the bound address")?;
    let root = Arc::new(root);
    let stopping = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stopping);
    let acceptor = thread::spawn(move || {
        for stream in listener.incoming() {
            if flag.load(Ordering::SeqCst) {
                break;
            }
            let Ok(stream) = stream else { continue };
            let root = Arc::clone(&root);
            thread::spawn(move || {
                // A client that hangs up or stalls is not our error.
                let _ = handle(&root, stream, log, extra);
            });
        }
    });
    Ok(Running {
        addr,
        stopping,
        acceptor,
    })
}

/// Reads one request from `stream`, answers it and closes the connection.
fn handle(root: &Path, stream: TcpStream, log: bool, extra: &[(&str, &str)]) -> io::Result<()> {
    stream.set_read_timeout(Some(Duration::from_secs(10)))?;
    let mut reader = BufReader::new(stream.try_clone()?);
    let mut request_line = String::new();
    reader.read_line(&mut request_line)?;
    // The headers are not needed; read past them so the client sees a clean close.
    let mut line = String::new();
    while reader.read_line(&mut line)? > 2 {
        line.clear();
    }
    let mut parts = request_line.split_whitespace();
    let (method, url) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""));
    let reply = match method {
        "GET" | "HEAD" => respond(root, url),
        _ => Reply::plain(405, "405 Method Not Allowed\n"),
    };
    if log {
        println!("{method} {url} -> {}", reply.status);
    }
    let mut head = format!(
        "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\n",
        reply.status,
        reason(reply.status),
        reply.content_type,
        reply.body.len()
    );
    let mut headers: Vec<(&str, &str)> = vec![
        ("Content-Security-Policy", CSP),
        ("X-Content-Type-Options", "nosniff"),
        // Always revalidate, so a rebuilt dist/ is what the next reload sees.
        ("Cache-Control", "no-cache"),
        ("Connection", "close"),
    ];
    if let Some(location) = &reply.location {
        headers.push(("Location", location));
    }
    headers.extend_from_slice(extra);
    for (name, value) in headers {
        head.push_str(&format!("{name}: {value}\r\n"));
    }
    head.push_str("\r\n");
    let mut out = io::BufWriter::new(stream);
    out.write_all(head.as_bytes())?;
    if method != "HEAD" {
        out.write_all(&reply.body)?;
    }
    out.flush()
}

fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        301 => "Moved Permanently",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        405 => "Method Not Allowed",
        _ => "",
    }
}

/// A response: status, body and the headers that vary by request.
struct Reply {
    status: u16,
    content_type: &'static str,
    body: Vec<u8>,
    location: Option<String>,
}

impl Reply {
    fn plain(status: u16, body: &str) -> Reply {
        Reply {
            status,
            content_type: "text/plain; charset=utf-8",
            body: body.as_bytes().to_vec(),
            location: None,
        }
    }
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

fn respond(root: &Path, url: &str) -> Reply {
    match resolve(root, url) {
        Resolved::File(path) => match fs::read(&path) {
            Ok(body) => Reply {
                status: 200,
                content_type: content_type(&path),
                body,
                location: None,
            },
            Err(e) if e.kind() == io::ErrorKind::NotFound => Reply::plain(404, "404 Not Found\n"),
            Err(_) => Reply::plain(403, "403 Forbidden\n"),
        },
        Resolved::Redirect(location) => Reply {
            location: Some(location),
            ..Reply::plain(301, "301 Moved Permanently\n")
        },
        Resolved::NotFound => Reply::plain(404, "404 Not Found\n"),
        Resolved::Forbidden => Reply::plain(403, "403 Forbidden\n"),
        Resolved::BadRequest => Reply::plain(400, "400 Bad Request\n"),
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
