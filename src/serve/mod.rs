//! The HTTP server around the router: connections bounded in number and in time, and a
//! shutdown that ends within a second.
//!
//! * **Header read and idle keep-alive** ([`Limits::header_read`]): hyper's header-read
//!   timeout, which runs from the moment a connection waits for a request (its first or
//!   its next one on keep-alive) until the request's headers are complete. A client
//!   dripping its headers or idling between requests is disconnected when it passes.
//! * **Body read** ([`Limits::body_read`]): tower-http's request-body deadline, from the
//!   end of the headers; a body still arriving then is answered 408 (problem+json) and
//!   the connection closed.
//! * **Open connections** ([`Limits::max_connections`]): one more is answered 503 and
//!   closed at once, with a log line (see [`refuse`]).
//! * **Shutdown**: when `shutdown` completes (SIGTERM/SIGINT in the binary, which also
//!   cancels running computations so that they answer 503 `Shutting down`), the listener
//!   closes, idle connections close, busy ones get [`Limits::shutdown_grace`] to finish
//!   their answer, and whatever is still open then (half-sent requests) is dropped.

pub mod limits;
pub mod refuse;

pub use limits::Limits;

use axum::Router;
use hyper_util::rt::{TokioIo, TokioTimer};
use hyper_util::server::graceful::GracefulShutdown;
use hyper_util::service::TowerToHyperService;
use std::future::Future;
use std::sync::Arc;
use tokio::net::TcpListener;
use tokio::sync::Semaphore;
use tower_http::timeout::RequestBodyDeadline;

/// Serve `app` on `listener` under `limits` until `shutdown` completes; returns when every
/// connection is closed or the shutdown grace has passed.
pub async fn serve(listener: TcpListener, app: Router, limits: Limits, shutdown: impl Future<Output = ()>) {
    let service = RequestBodyDeadline::new(app, limits.body_read);
    let mut http = hyper::server::conn::http1::Builder::new();
    http.timer(TokioTimer::new())
        .header_read_timeout(limits.header_read)
        .max_headers(limits::HYPER_MAX_HEADERS);
    let graceful = GracefulShutdown::new();
    let permits = Arc::new(Semaphore::new(limits.max_connections));
    let mut refusals = refuse::Refusals::default();
    tokio::pin!(shutdown);
    loop {
        let (stream, peer) = tokio::select! {
            accepted = listener.accept() => match accepted {
                Ok(c) => c,
                Err(e) => {
                    refusals.accept_error(&e).await;
                    continue;
                }
            },
            () = &mut shutdown => break,
        };
        let Ok(permit) = permits.clone().try_acquire_owned() else {
            refusals.refuse(stream, peer, limits.max_connections);
            continue;
        };
        let _ = stream.set_nodelay(true);
        let conn = http.serve_connection(TokioIo::new(stream), TowerToHyperService::new(service.clone()));
        let conn = graceful.watch(conn);
        let header_read = limits.header_read;
        tokio::spawn(async move {
            if let Err(e) = conn.await {
                if e.is_timeout() {
                    tracing::info!(
                        "connection from {peer} closed: no complete request within {:.1} s (headers too slow, or idle keep-alive)",
                        header_read.as_secs_f64()
                    );
                } else {
                    tracing::debug!("connection from {peer}: {e}");
                }
            }
            drop(permit);
        });
    }
    drop(listener);
    let open = graceful.count();
    if tokio::time::timeout(limits.shutdown_grace, graceful.shutdown())
        .await
        .is_err()
    {
        tracing::info!(
            "shutting down: {open} connection(s) were open; those still open after {:.1} s are dropped",
            limits.shutdown_grace.as_secs_f64()
        );
    }
}
