//! The HTTP/JSON service around a [`Decider`] (axum + tokio).
//!
//! Every bad request gets a JSON error naming the field (`{"error": …, "field": …}`):
//! 400 for malformed JSON or frames, 413 for bodies over the limit, 429 for a new
//! intersection beyond `max_intersections`; handlers never panic on input, and one bad
//! frame never affects another intersection. A background task, once a second, logs
//! intersections whose frames stopped (wall clock) for longer than the watchdog period
//! and forgets those silent for longer than `evict_after_s`, so the service's state and
//! `/v1/health` stay bounded. `/v1/model` names the model's layout and the sites it
//! serves (`vclight serve --site`).

use crate::decider::{Decider, DeployError};
use crate::frame::Frame;
use axum::extract::rejection::JsonRejection;
use axum::extract::{DefaultBodyLimit, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde_json::{json, Value};
use std::collections::BTreeSet;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::Instant;

/// Largest accepted request body (bytes).
pub const BODY_LIMIT: usize = 256 * 1024;

/// Most ids of each kind (live, stale) listed by `/v1/health`.
pub const HEALTH_IDS: usize = 100;

/// Shared service state.
pub struct AppState {
    decider: Mutex<Decider>,
    started: Instant,
    decisions: AtomicU64,
}

impl AppState {
    /// The decider, even if a panicking thread poisoned its lock (its state is updated
    /// only after a decision succeeded, so it is never half-written).
    fn decider(&self) -> MutexGuard<'_, Decider> {
        match self.decider.lock() {
            Ok(d) => d,
            Err(p) => p.into_inner(),
        }
    }
}

/// A JSON error response.
fn error(status: StatusCode, field: &str, message: &str) -> Response {
    (status, Json(json!({ "error": message, "field": field }))).into_response()
}

async fn decide(
    State(st): State<Arc<AppState>>,
    body: Result<Json<Frame>, JsonRejection>,
) -> Response {
    let frame = match body {
        Ok(Json(f)) => f,
        Err(JsonRejection::BytesRejection(e)) => {
            return error(StatusCode::PAYLOAD_TOO_LARGE, "body", &e.body_text())
        }
        Err(e) => {
            let text = e.body_text();
            // serde names the offending field in its message ("missing field `lanes`").
            let field = text.split('`').nth(1).unwrap_or("body").to_string();
            let status = if e.status() == StatusCode::PAYLOAD_TOO_LARGE {
                StatusCode::PAYLOAD_TOO_LARGE
            } else {
                StatusCode::BAD_REQUEST
            };
            return error(status, &field, &text);
        }
    };
    let res = st.decider().decide(&frame);
    match res {
        Ok(out) => {
            st.decisions.fetch_add(1, Ordering::Relaxed);
            Json(out).into_response()
        }
        Err(DeployError::BadFrame { field, message }) => {
            error(StatusCode::BAD_REQUEST, &field, &message)
        }
        Err(e @ DeployError::Full { .. }) => error(
            StatusCode::TOO_MANY_REQUESTS,
            "intersection",
            &e.to_string(),
        ),
        Err(
            e @ (DeployError::Model(_) | DeployError::Config { .. } | DeployError::Site { .. }),
        ) => error(StatusCode::INTERNAL_SERVER_ERROR, "model", &e.to_string()),
    }
}

async fn health(State(st): State<Arc<AppState>>) -> Json<Value> {
    let d = st.decider();
    let h = d.health(Instant::now(), HEALTH_IDS);
    let cfg = *d.config();
    drop(d);
    Json(json!({
        "status": "ok",
        "uptime_s": st.started.elapsed().as_secs_f64(),
        "decisions": st.decisions.load(Ordering::Relaxed),
        "intersections": h.live_ids,
        "intersections_omitted": h.live - h.live_ids.len(),
        "fallback": h.stale_ids,
        "fallback_omitted": h.stale - h.stale_ids.len(),
        "counts": {
            "known": h.known,
            "live": h.live,
            "stale": h.stale,
            "in_fallback": h.in_fallback,
            "restarts": h.restarts,
            "evicted": h.evicted,
            "model_errors": h.model_errors,
        },
        "watchdog_s": cfg.watchdog_s,
        "max_intersections": cfg.max_intersections,
        "evict_after_s": cfg.evict_after_s,
    }))
}

async fn model(State(st): State<Arc<AppState>>) -> Json<Value> {
    let d = st.decider();
    let m = d.meta();
    Json(json!({
        "algorithm": m.algo,
        "state_scheme": m.partition.scheme,
        "cells": m.partition.cells,
        "first_cell_m": m.partition.first_cell_m,
        "range_trained_m": m.range_m,
        "min_range_m": m.partition.min_range(),
        "green_s": m.green_s,
        "normaliser": m.normaliser,
        "episodes": m.episode,
        "training_summary": m.summary,
        "guard": d.config().guard,
        "settings": d.config(),
        "layout": m.layout,
        "sites": d
            .sites()
            .map(|s| {
                json!({
                    "intersection": s.intersection(),
                    "traffic_light": s.site().layout.id,
                    "file": s.file(),
                    "range_m": s.site().range_m,
                    "actions": s.site().layout.actions,
                })
            })
            .collect::<Vec<_>>(),
    }))
}

/// The service's router.
pub fn router(decider: Decider) -> (Router, Arc<AppState>) {
    let state = Arc::new(AppState {
        decider: Mutex::new(decider),
        started: Instant::now(),
        decisions: AtomicU64::new(0),
    });
    let r = Router::new()
        .route("/v1/decide", post(decide))
        .route("/v1/health", get(health))
        .route("/v1/model", get(model))
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .with_state(state.clone());
    (r, state)
}

/// Once a second: forgets intersections silent for longer than `evict_after_s`, and
/// logs, once per outage, those whose frames stopped for longer than the watchdog
/// period (wall clock).
pub async fn watchdog(state: Arc<AppState>) {
    let mut reported: BTreeSet<String> = BTreeSet::new();
    loop {
        tokio::time::sleep(std::time::Duration::from_secs(1)).await;
        let (stale, known) = {
            let mut d = state.decider();
            let now = Instant::now();
            d.evict_idle(now);
            (d.stale(now), d.intersections())
        };
        for id in &stale {
            if !reported.contains(id) {
                tracing::warn!("intersection {id}: no frame for over the watchdog period: its next answer is the fixed-time fallback");
            }
        }
        for id in reported.iter() {
            if stale.binary_search(id).is_err() && known.binary_search(id).is_ok() {
                tracing::info!("intersection {id}: frames are back");
            }
        }
        reported = stale.into_iter().collect();
    }
}

/// Serves on `addr` until Ctrl-C.
pub async fn serve(decider: Decider, addr: std::net::SocketAddr) -> std::io::Result<()> {
    let (app, state) = router(decider);
    tokio::spawn(watchdog(state));
    let listener = tokio::net::TcpListener::bind(addr)
        .await
        .map_err(|e| std::io::Error::new(e.kind(), format!("cannot listen on {addr}: {e}")))?;
    tracing::info!("vclight serving on http://{}", listener.local_addr()?);
    eprintln!("vclight serving on http://{}", listener.local_addr()?);
    axum::serve(listener, app)
        .with_graceful_shutdown(async {
            let _ = tokio::signal::ctrl_c().await;
        })
        .await
}
