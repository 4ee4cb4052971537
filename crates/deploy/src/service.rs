//! The HTTP/JSON service around a [`Decider`] (axum + tokio).
//!
//! Every bad request gets a JSON error naming the field (`{"error": …, "field": …}`):
//! 400 for malformed JSON or frames, 413 for bodies over the limit; handlers never
//! panic on input, and one bad frame never affects another intersection. A background
//! watchdog logs intersections whose frames stopped (by wall clock) for longer than the
//! watchdog period; their next answer is a fixed-time fallback (see [`crate::decider`]).

use crate::decider::{Decider, DeployError, Frame};
use axum::extract::rejection::JsonRejection;
use axum::extract::{DefaultBodyLimit, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde_json::{json, Value};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// Largest accepted request body (bytes).
pub const BODY_LIMIT: usize = 256 * 1024;

/// Shared service state.
pub struct AppState {
    decider: Mutex<Decider>,
    started: Instant,
    last_seen: Mutex<HashMap<String, Instant>>,
    decisions: Mutex<u64>,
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
    let id = frame.intersection.clone();
    let res = {
        let mut d = match st.decider.lock() {
            Ok(d) => d,
            Err(p) => p.into_inner(),
        };
        d.decide(&frame)
    };
    match res {
        Ok(out) => {
            if let Ok(mut seen) = st.last_seen.lock() {
                seen.insert(id, Instant::now());
            }
            if let Ok(mut n) = st.decisions.lock() {
                *n += 1;
            }
            Json(out).into_response()
        }
        Err(DeployError::BadFrame { field, message }) => {
            error(StatusCode::BAD_REQUEST, &field, &message)
        }
        Err(e @ DeployError::Model(_)) => {
            error(StatusCode::INTERNAL_SERVER_ERROR, "model", &e.to_string())
        }
    }
}

async fn health(State(st): State<Arc<AppState>>) -> Json<Value> {
    let watchdog = st
        .decider
        .lock()
        .map(|d| d.config().watchdog_s)
        .unwrap_or(30.0);
    let (mut live, mut stale) = (Vec::new(), Vec::new());
    if let Ok(seen) = st.last_seen.lock() {
        for (id, t) in seen.iter() {
            if t.elapsed().as_secs_f64() > watchdog {
                stale.push(id.clone());
            } else {
                live.push(id.clone());
            }
        }
    }
    live.sort();
    stale.sort();
    let n = st.decisions.lock().map(|n| *n).unwrap_or(0);
    Json(json!({
        "status": "ok",
        "uptime_s": st.started.elapsed().as_secs_f64(),
        "decisions": n,
        "intersections": live,
        "fallback": stale,
        "watchdog_s": watchdog,
    }))
}

async fn model(State(st): State<Arc<AppState>>) -> Json<Value> {
    let d = match st.decider.lock() {
        Ok(d) => d,
        Err(p) => p.into_inner(),
    };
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
    }))
}

/// The service's router.
pub fn router(decider: Decider) -> (Router, Arc<AppState>) {
    let state = Arc::new(AppState {
        decider: Mutex::new(decider),
        started: Instant::now(),
        last_seen: Mutex::new(HashMap::new()),
        decisions: Mutex::new(0),
    });
    let r = Router::new()
        .route("/v1/decide", post(decide))
        .route("/v1/health", get(health))
        .route("/v1/model", get(model))
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .with_state(state.clone());
    (r, state)
}

/// Logs, once per outage, intersections whose frames stopped for longer than the
/// watchdog period (wall clock).
pub async fn watchdog(state: Arc<AppState>) {
    let mut reported: HashMap<String, bool> = HashMap::new();
    loop {
        tokio::time::sleep(std::time::Duration::from_secs(1)).await;
        let watchdog = state
            .decider
            .lock()
            .map(|d| d.config().watchdog_s)
            .unwrap_or(30.0);
        let seen: Vec<(String, f64)> = match state.last_seen.lock() {
            Ok(s) => s
                .iter()
                .map(|(k, t)| (k.clone(), t.elapsed().as_secs_f64()))
                .collect(),
            Err(_) => continue,
        };
        for (id, age) in seen {
            let stale = age > watchdog;
            let was = reported.insert(id.clone(), stale).unwrap_or(false);
            if stale && !was {
                tracing::warn!("intersection {id}: no frame for {age:.0} s: on the fixed-time plan until frames return");
            } else if !stale && was {
                tracing::info!("intersection {id}: frames are back, model control resumes");
            }
        }
    }
}

/// Serves on `addr` until Ctrl-C.
pub async fn serve(decider: Decider, addr: std::net::SocketAddr) -> std::io::Result<()> {
    let (app, state) = router(decider);
    tokio::spawn(watchdog(state));
    let listener = tokio::net::TcpListener::bind(addr).await?;
    tracing::info!("vclight serving on http://{}", listener.local_addr()?);
    eprintln!("vclight serving on http://{}", listener.local_addr()?);
    axum::serve(listener, app)
        .with_graceful_shutdown(async {
            let _ = tokio::signal::ctrl_c().await;
        })
        .await
}
