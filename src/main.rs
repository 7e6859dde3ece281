//! granulab server: `cargo run --release` serves the API and the web page on
//! 127.0.0.1:8080 with the built-in material library. `--addr HOST:PORT` or the
//! environment variable `GRANULAB_ADDR` overrides (port 0 picks a free port; the log
//! says which). `--max-connections N` (default 512), `--header-timeout-s S` (headers and
//! idle keep-alive, default 10) and `--body-timeout-s S` (default 30) set the connection
//! limits. SIGINT and SIGTERM shut it down within a second: running computations are
//! cancelled and answered 503 `Shutting down`.

use granulab::serve::Limits;
use std::net::SocketAddr;
use std::time::Duration;
use tracing_subscriber::EnvFilter;

const USAGE: &str = "usage: granulab [--addr HOST:PORT] [--max-connections N] [--header-timeout-s S] [--body-timeout-s S]   (default 127.0.0.1:8080 or GRANULAB_ADDR, 512, 10, 30)";

fn value<T: std::str::FromStr>(flag: &str, v: Option<String>) -> Result<T, String> {
    let v = v.ok_or(format!("{flag} needs a value; {USAGE}"))?;
    v.parse().map_err(|_| format!("{flag} {v:?} is not valid; {USAGE}"))
}

fn seconds(flag: &str, v: Option<String>) -> Result<Duration, String> {
    let s: f64 = value(flag, v)?;
    if !(0.05..=3600.0).contains(&s) {
        return Err(format!("{flag} {s} is out of range: allowed [0.05, 3600] s"));
    }
    Ok(Duration::from_secs_f64(s))
}

fn config() -> Result<(SocketAddr, Limits), String> {
    let mut args = std::env::args().skip(1);
    let mut addr = std::env::var("GRANULAB_ADDR").ok();
    let mut limits = Limits::default();
    while let Some(a) = args.next() {
        let (flag, inline) = match a.split_once('=') {
            Some((f, v)) if f.starts_with("--") => (f.to_string(), Some(v.to_string())),
            _ => (a.clone(), None),
        };
        let mut next = || inline.clone().or_else(|| args.next());
        match flag.as_str() {
            "--addr" => addr = Some(value(&flag, next())?),
            "--max-connections" => {
                limits.max_connections = value(&flag, next())?;
                if limits.max_connections == 0 {
                    return Err(format!("--max-connections must be at least 1; {USAGE}"));
                }
            }
            "--header-timeout-s" => limits.header_read = seconds(&flag, next())?,
            "--body-timeout-s" => limits.body_read = seconds(&flag, next())?,
            "-h" | "--help" => {
                println!("{USAGE}");
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other:?}; {USAGE}")),
        }
    }
    let addr = addr.unwrap_or_else(|| "127.0.0.1:8080".into());
    let addr = addr.parse().map_err(|e| format!("invalid address {addr:?}: {e}"))?;
    Ok((addr, limits))
}

/// SIGTERM or SIGINT, registered now (before the server says it listens), so that a
/// signal arriving at any later moment shuts it down gracefully.
fn shutdown_signal() -> impl std::future::Future<Output = ()> {
    #[cfg(unix)]
    let signals = {
        use tokio::signal::unix::{SignalKind, signal};
        (signal(SignalKind::terminate()), signal(SignalKind::interrupt()))
    };
    async move {
        #[cfg(unix)]
        match signals {
            (Ok(mut term), Ok(mut int)) => {
                tokio::select! {
                    _ = term.recv() => {},
                    _ = int.recv() => {},
                }
            }
            _ => {
                tracing::error!("cannot listen for SIGTERM/SIGINT; the server stops only when killed");
                std::future::pending::<()>().await;
            }
        }
        #[cfg(not(unix))]
        let _ = tokio::signal::ctrl_c().await;
        // Running computations stop at their next budget check (well under a second) and
        // answer 503 Shutting down.
        granulab::numerics::budget::cancel_all();
        tracing::info!("shutting down: computations cancelled");
    }
}

#[tokio::main]
async fn main() {
    use std::io::IsTerminal;
    tracing_subscriber::fmt()
        .with_ansi(std::io::stdout().is_terminal())
        .with_env_filter(EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new("info,tower_http=info")))
        .init();
    let (addr, limits) = match config() {
        Ok(c) => c,
        Err(e) => {
            eprintln!("granulab: {e}");
            std::process::exit(2);
        }
    };
    let listener = match tokio::net::TcpListener::bind(addr).await {
        Ok(l) => l,
        Err(e) => {
            eprintln!("granulab: cannot bind {addr}: {e}");
            std::process::exit(1);
        }
    };
    let shutdown = shutdown_signal();
    let app = granulab::api::app();
    let local = listener.local_addr().expect("bound address");
    tracing::info!(
        "granulab {} listening on http://{local} ({} materials; at most {} connections, {:.1} s for headers and idle keep-alive, {:.1} s for a body)",
        env!("CARGO_PKG_VERSION"),
        granulab::materials::library().materials.len(),
        limits.max_connections,
        limits.header_read.as_secs_f64(),
        limits.body_read.as_secs_f64()
    );
    granulab::serve::serve(listener, app, limits, shutdown).await;
    tracing::info!("stopped");
    // the blocking pool's cancelled computations are not waited for
    std::process::exit(0);
}
