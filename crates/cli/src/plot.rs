//! PNG plots (plotters, bitmap backend) with an embedded DejaVu Sans, so no system font
//! library is needed.

use anyhow::{Context, Result};
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../assets/DejaVuSans.ttf");
        // Registration only fails on a malformed font, which the embedded one is not.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

/// A named line of `(x, mean, std)` points.
pub type Series = (String, Vec<(f64, f64, f64)>);

const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

fn range_of(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if (hi - lo).abs() < 1e-9 {
        return (lo - 1.0, hi + 1.0);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// One line per series of `(x, mean, std)` points with ±std error bars.
pub fn metric_vs_flow(path: &Path, metric: &str, series: &[Series]) -> Result<()> {
    lines(path, metric, "flow (veh/h)", metric, series, true)
}

/// A line chart; `error_bars` draws ±std bars at each point.
pub fn lines(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    error_bars: bool,
) -> Result<()> {
    register_font();
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).with_context(|| format!("creating {}", d.display()))?;
    }
    // A method that fails (a gridlocked run) can sit orders of magnitude above the rest
    // and flatten every other line: then the y axis is logarithmic (values drawn as
    // log10, labelled in the original unit).
    let means: Vec<f64> = series
        .iter()
        .flat_map(|(_, p)| p.iter().map(|q| q.1))
        .collect();
    let lo = means.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = means.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let log = lo > 0.0 && hi / lo > 30.0;
    let series: Vec<Series> = if log {
        series
            .iter()
            .map(|(n, pts)| {
                let pts = pts
                    .iter()
                    .map(|&(x, m, sd)| {
                        // The bar's lower end clamps at a tenth of the mean.
                        let low = (m - sd).max(m / 10.0);
                        let (lm, lh) = (m.log10(), (m + sd).log10());
                        // Asymmetric in log space: keep the larger half (drawn both ways).
                        (x, lm, (lh - lm).max(lm - low.log10()))
                    })
                    .collect();
                (n.clone(), pts)
            })
            .collect()
    } else {
        series.to_vec()
    };
    let series = &series[..];
    let y_label = if log {
        format!("{y_label} (log scale)")
    } else {
        y_label.to_string()
    };
    let tmp = path.with_extension("tmp.png");
    {
        let root = BitMapBackend::new(&tmp, (900, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let (x0, x1) = range_of(series.iter().flat_map(|(_, p)| p.iter().map(|q| q.0)));
        let (y0, y1) = range_of(series.iter().flat_map(|(_, p)| {
            p.iter().flat_map(move |q| {
                if error_bars {
                    vec![q.1 - q.2, q.1 + q.2]
                } else {
                    vec![q.1]
                }
            })
        }));
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let unlog = |v: &f64| {
            if log {
                format!("{:.0}", 10f64.powf(*v))
            } else {
                format!("{v:.1}")
            }
        };
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label.as_str())
            .y_label_formatter(&unlog)
            .label_style(("sans-serif", 14))
            .draw()?;
        for (i, (name, pts)) in series.iter().enumerate() {
            let c = COLORS[i % COLORS.len()];
            chart
                .draw_series(LineSeries::new(
                    pts.iter().map(|p| (p.0, p.1)),
                    c.stroke_width(2),
                ))?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                });
            chart.draw_series(pts.iter().map(|p| Circle::new((p.0, p.1), 3, c.filled())))?;
            if error_bars {
                chart.draw_series(pts.iter().map(|p| {
                    ErrorBar::new_vertical(p.0, p.1 - p.2, p.1, p.1 + p.2, c.stroke_width(1), 8)
                }))?;
            }
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()?;
        root.present()?;
    }
    std::fs::rename(&tmp, path).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// The evaluation plots: `plots/<metric>.png`, each metric against the flow, one line
/// per controller.
pub fn summary_plots(out: &Path, summary: &vclight_eval::Summary) -> Result<()> {
    for (k, name) in vclight_core::metrics::Metrics::NAMES.iter().enumerate() {
        let series: Vec<Series> = vclight_eval::summary_series(summary, k);
        metric_vs_flow(
            &out.join("plots").join(format!("{name}.png")),
            name,
            &series,
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_linear_and_log_plots() {
        let tmp = std::env::temp_dir().join(format!("vclight-plot-{}", std::process::id()));
        let a: Series = ("a".into(), vec![(1.0, 10.0, 1.0), (2.0, 20.0, 2.0)]);
        let b: Series = ("b".into(), vec![(1.0, 12.0, 1.0), (2.0, 9000.0, 9000.0)]);
        for (name, s) in [("lin", vec![a.clone()]), ("log", vec![a, b])] {
            let p = tmp.join(format!("{name}.png"));
            lines(&p, name, "x", "y", &s, true).unwrap();
            assert!(std::fs::metadata(&p).unwrap().len() > 1000, "{name}");
        }
        std::fs::remove_dir_all(&tmp).ok();
    }
}
