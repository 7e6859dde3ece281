//! The mismatch chart of an export: the restitution against the impact velocity, granulab's
//! calibration and the code's model.

use super::export::Export;
use crate::charts::{Series, line_chart_svg};

/// Restitution against velocity: granulab's law and the code's model.
pub fn mismatch_chart(x: &Export) -> String {
    let g: Vec<_> = x
        .mismatch
        .iter()
        .map(|m| (m.granulab.speed, m.granulab.restitution))
        .collect();
    let c: Vec<_> = x.mismatch.iter().map(|m| (m.code.speed, m.code.restitution)).collect();
    line_chart_svg(
        &format!(
            "Restitution: granulab's law and {} {}",
            x.model.code().name(),
            x.model.name()
        ),
        "impact velocity, m/s",
        "restitution e",
        &[
            Series::new("granulab (calibration)", g),
            Series::new(format!("{} {}", x.model.code().name(), x.model.name()), c),
        ],
        false,
        false,
        640,
        400,
    )
}
