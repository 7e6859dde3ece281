//! granulab server: `cargo run --release` serves the API and the web page on
//! 127.0.0.1:8080 with the built-in material library. `--addr HOST:PORT` or the
//! environment variable `GRANULAB_ADDR` overrides (port 0 picks a free port; the log
//! says which). SIGINT and SIGTERM shut it down gracefully.

use std::net::SocketAddr;
use tracing_subscriber::EnvFilter;

fn address() -> Result<SocketAddr, String> {
    let mut args = std::env::args().skip(1);
    let mut addr = std::env::var("GRANULAB_ADDR").ok();
    while let Some(a) = args.next() {
        match a.as_str() {
            "--addr" => addr = Some(args.next().ok_or("--addr needs HOST:PORT")?),
            s if s.starts_with("--addr=") => addr = Some(s["--addr=".len()..].to_string()),
            "-h" | "--help" => {
                println!("usage: granulab [--addr HOST:PORT]   (default 127.0.0.1:8080, or GRANULAB_ADDR)");
                std::process::exit(0);
            }
            other => {
                return Err(format!(
                    "unknown argument {other:?}; usage: granulab [--addr HOST:PORT]"
                ));
            }
        }
    }
    let addr = addr.unwrap_or_else(|| "127.0.0.1:8080".into());
    addr.parse().map_err(|e| format!("invalid address {addr:?}: {e}"))
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        if let Ok(mut s) = tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            s.recv().await;
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = terminate => {},
    }
    // Running computations stop at their next budget check (well under a second).
    granulab::numerics::budget::cancel_all();
    tracing::info!("shutting down: computations cancelled");
}

#[tokio::main]
async fn main() {
    use std::io::IsTerminal;
    tracing_subscriber::fmt()
        .with_ansi(std::io::stdout().is_terminal())
        .with_env_filter(EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new("info,tower_http=info")))
        .init();
    let addr = match address() {
        Ok(a) => a,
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
    let local = listener.local_addr().expect("bound address");
    tracing::info!(
        "granulab {} listening on http://{local} ({} materials)",
        env!("CARGO_PKG_VERSION"),
        granulab::materials::library().materials.len()
    );
    if let Err(e) = axum::serve(listener, granulab::api::app())
        .with_graceful_shutdown(shutdown_signal())
        .await
    {
        eprintln!("granulab: server error: {e}");
        std::process::exit(1);
    }
}
