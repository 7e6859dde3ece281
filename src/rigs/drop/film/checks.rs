//! What a film's fits say about the settings the user stated: the fitted acceleration
//! against gravity (a wrong fps or pixel size scales it), the tracked diameter against the
//! stated one, missing frames from the frame numbers and from the steps between frames,
//! the fits' residuals against the tracking's precision, and where the fits were
//! evaluated. Each finding is a warning in words with the value it implies.

use super::FilmGeometry;
use super::times::{Clock, TimeSource};
use crate::math::Real;
use crate::rigs::drop::measure::{Evaluated, FilmMeasurement, TrackedFrame};

/// Beyond three times its uncertainty, a fitted gravity may differ from g by this
/// fraction before a setting is called wrong: the drag model's own error (its v² scaling
/// between the fall and the rebound) and the tracking's error correlated from frame to
/// frame, which the fits' covariance does not see. A wrong fps by ×2 moves it ×4, a
/// wrong pixel size by ×2 moves it ×2.
pub const GRAVITY_MARGIN: Real = 0.15;
/// RMS residual of the fits above which the frames' times or the tracking are suspect, px
/// (the tracker's precision is a few hundredths of a pixel).
pub const RESIDUAL_LIMIT_PX: Real = 0.3;

/// Gravity the fits imply and its standard error, m/s²: the fall's acceleration is g less
/// the drag, the rebound's g plus it; with the drag ∝ v² the rebound's drag is e² times
/// the fall's at the evaluated speeds, whence g = a_fall + (a_rise − a_fall)/(1 + e²).
pub fn implied_gravity(m: &FilmMeasurement) -> (Real, Real) {
    let [(a1, s1), (a2, s2)] = m.downward_acceleration;
    let e2 = m.restitution.powi(2);
    let w = 1.0 / (1.0 + e2);
    (a1 + w * (a2 - a1), (((1.0 - w) * s1).powi(2) + (w * s2).powi(2)).sqrt())
}

/// The warnings of a measured film.
pub fn warnings(
    g: &FilmGeometry,
    clock: &Clock,
    frames: &[TrackedFrame],
    m: Option<&FilmMeasurement>,
    radius_px: Option<Real>,
) -> Vec<String> {
    let mut w = Vec::new();
    gaps(clock, &mut w);
    if clock.source == TimeSource::Order {
        steps(frames, &mut w);
    }
    if g.plate_row_px.is_some() && !g.uses_plate_row() {
        w.push("plate_row_px is used for a horizontal plate only: on this inclined plate the pixels below it are not left out and the fits are evaluated where they meet".into());
    }
    diameter(g, radius_px, &mut w);
    let Some(m) = m else { return w };
    if let Evaluated::PlateNotReached(_) = m.evaluated {
        w.push(format!(
            "the fits were evaluated {}; check plate_row_px",
            m.evaluated.words(g.pixel_size_m)
        ));
    }
    let rms_px = m.rms_residual_m / g.pixel_size_m;
    if rms_px > RESIDUAL_LIMIT_PX {
        w.push(format!(
            "the fits' RMS residual is {rms_px:.2} px, far above the tracking's precision of a few hundredths of a pixel: a frame may be missing, the frame times uneven, or another object tracked in some frames; e may be wrong by more than its uncertainty"
        ));
    }
    gravity(g, m, &mut w);
    w
}

fn gaps(clock: &Clock, w: &mut Vec<String>) {
    if clock.gaps.is_empty() {
        return;
    }
    let total: u64 = clock.gaps.iter().map(|g| g.1).sum();
    let list: Vec<String> = clock
        .gaps
        .iter()
        .take(10)
        .map(|(n, k)| {
            if *k == 1 {
                format!("{}", n + 1)
            } else {
                format!("{}–{}", n + 1, n + k)
            }
        })
        .collect();
    w.push(format!(
        "{total} frames are missing by {}: {}; the fits use each frame's own time",
        clock.source.words(),
        list.join(", ")
    ));
}

/// Missing frames in a film timed by its order: a step between two frames about twice
/// the mean of its neighbours' in the same direction.
fn steps(frames: &[TrackedFrame], w: &mut Vec<String>) {
    let f: Vec<&TrackedFrame> = frames.iter().filter(|f| !f.touches_edge).collect();
    let d: Vec<Real> = f.windows(2).map(|p| p[1].y_px - p[0].y_px).collect();
    let mut after = Vec::new();
    for k in 1..d.len().saturating_sub(1) {
        let p = 0.5 * (d[k - 1] + d[k + 1]);
        let same = d[k - 1].signum() == d[k].signum() && d[k].signum() == d[k + 1].signum();
        if same && p.abs() > 0.5 && (d[k] / p - 2.0).abs() < 0.3 {
            after.push(f[k].frame);
        }
    }
    if !after.is_empty() {
        let list: Vec<String> = after.iter().take(10).map(|n| n.to_string()).collect();
        w.push(format!(
            "the granule moved about twice as far as expected after frame {}: a frame seems missing there (the times come from the order of upload); send frame_index or numbered file names",
            list.join(", ")
        ));
    }
}

fn diameter(g: &FilmGeometry, radius_px: Option<Real>, w: &mut Vec<String>) {
    let (Some(d), Some(r)) = (g.diameter_m, radius_px) else {
        return;
    };
    let tracked = 2.0 * r * g.pixel_size_m;
    let allowed = 0.1 + 1.0 / r.max(1.0);
    if (tracked / d - 1.0).abs() > allowed {
        w.push(format!(
            "the tracked diameter, {:.3} mm at the stated pixel size, differs from the stated {:.3} mm by {:+.0} % (more than the {:.0} % tracking allows): the pixel size or the diameter may be wrong (the pixel size the stated diameter implies is {:.3e} m)",
            tracked * 1e3,
            d * 1e3,
            100.0 * (tracked / d - 1.0),
            100.0 * allowed,
            d / (2.0 * r)
        ));
    }
}

fn gravity(g: &FilmGeometry, m: &FilmMeasurement, w: &mut Vec<String>) {
    let (a, s) = implied_gravity(m);
    let q = a / g.gravity;
    if !q.is_finite() || q <= 0.0 {
        return;
    }
    if (q - 1.0).abs() > 3.0 * s / g.gravity + GRAVITY_MARGIN {
        w.push(format!(
            "the fits imply gravity {a:.2} ± {s:.2} m/s² against {:.2}: the stated fps or pixel size is likely wrong (if the pixel size is right, the film was taken at {:.4e} fps; if the fps is right, a pixel is {:.4e} m); e, a ratio of speeds, does not depend on either, but the velocities do",
            g.gravity,
            g.fps * (g.gravity / a).sqrt(),
            g.pixel_size_m * g.gravity / a
        ));
    }
}
