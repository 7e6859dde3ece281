//! The HTTP service: thin handlers that parse, call the core or the engine, and
//! serialize. One `app()` is shared by the binary and the tests.

pub mod body;
pub mod compression;
pub mod compression_analysis;
pub mod compression_fit;
pub mod compute;
pub mod dem_export;
pub mod drop;
pub mod drop_analysis;
pub mod drop_fields;
pub mod drop_request;
pub mod drop_series;
pub mod error;
pub mod film_frames;
pub mod film_upload;
pub mod http_limits;
pub mod impact;
pub mod impact_request;
pub mod json;
pub mod json_check;
pub mod law_echo;
pub mod law_parse;
pub mod law_schema;
pub mod materials;
pub mod models;
pub mod negotiate;
pub mod reproduction_row;
pub mod spelling;
pub mod static_files;
pub mod uploads;
pub mod validate;
pub mod work_precision;

use axum::Router;
use axum::http::Request;
use axum::routing::{MethodRouter, get, post};
use compute::ComputePool;
use error::ApiError;
use std::time::Duration;
use tower_http::LatencyUnit;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::trace::{DefaultOnResponse, TraceLayer};
use tracing::Level;

/// Shared state of the handlers.
#[derive(Clone, Debug)]
pub struct AppState {
    /// Computation slots and budget.
    pub pool: ComputePool,
}

/// Every route: (method, path as in openapi.yaml). The router is built from this list,
/// and a test checks it against the spec.
pub fn routes() -> Vec<(&'static str, &'static str, MethodRouter<AppState>)> {
    vec![
        ("get", "/healthz", get(static_files::healthz)),
        ("get", "/openapi.yaml", get(static_files::openapi)),
        ("get", "/openapi.json", get(static_files::openapi_json)),
        ("get", "/", get(static_files::index)),
        ("get", "/static/{file}", get(static_files::file)),
        ("get", "/api/v1/materials", get(materials::list)),
        ("get", "/api/v1/materials/{id}", get(materials::get_one)),
        ("get", "/api/v1/models", get(models::list)),
        ("get", "/api/v1/reproduction", get(static_files::reproduction)),
        ("get", "/api/v1/reproduction/rows/{id}", get(reproduction_row::get_one)),
        ("post", "/api/v1/impact", post(impact::post_impact)),
        ("post", "/api/v1/work-precision", post(work_precision::post)),
        ("post", "/api/v1/compression", post(compression::post)),
        ("post", "/api/v1/compression/series", post(compression::post_series)),
        (
            "post",
            "/api/v1/compression/analysis",
            post(compression_analysis::post_analysis),
        ),
        ("post", "/api/v1/compression/fit", post(compression_fit::post)),
        ("post", "/api/v1/drop", post(drop::post)),
        ("post", "/api/v1/dem-export", post(dem_export::post)),
        ("post", "/api/v1/drop/series", post(drop_series::post_series)),
        ("post", "/api/v1/drop/sweep", post(drop_series::post_sweep)),
        ("post", "/api/v1/drop/frames", post(drop_series::post_frames)),
        (
            "post",
            "/api/v1/drop/analysis",
            post(drop_analysis::post).layer(axum::extract::DefaultBodyLimit::max(drop_analysis::FILM_BODY_LIMIT)),
        ),
    ]
}

/// The application with the default pool (2 jobs per core, 10 s budget each).
pub fn app() -> Router {
    let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
    app_with(ComputePool::new(2 * cores, Duration::from_secs(10)))
}

/// The application with an explicit computation pool.
pub fn app_with(pool: ComputePool) -> Router {
    // the presets' fitted friction and tilt, computed once before any request needs them
    crate::rigs::drop::presets::warm();
    static_files::warm_openapi_json();
    let mut router = Router::new();
    for (_, path, handler) in routes() {
        router = router.route(path, handler);
    }
    router
        .fallback(|| async { ApiError::not_found("no such route; see /openapi.yaml") })
        .method_not_allowed_fallback(|| async {
            ApiError::new(
                axum::http::StatusCode::METHOD_NOT_ALLOWED,
                "Method not allowed",
                "see /openapi.yaml for the methods of this route",
            )
        })
        .with_state(AppState { pool })
        .layer(axum::middleware::from_fn(http_limits::check))
        .layer(PropagateRequestIdLayer::x_request_id())
        .layer(
            TraceLayer::new_for_http()
                .make_span_with(|req: &Request<_>| {
                    let id = req
                        .headers()
                        .get("x-request-id")
                        .and_then(|v| v.to_str().ok())
                        .unwrap_or("-")
                        .to_string();
                    tracing::info_span!("request", method = %req.method(), uri = %req.uri(), request_id = %id)
                })
                .on_response(
                    DefaultOnResponse::new()
                        .level(Level::INFO)
                        .latency_unit(LatencyUnit::Micros),
                ),
        )
        .layer(SetRequestIdLayer::x_request_id(MakeRequestUuid))
}
