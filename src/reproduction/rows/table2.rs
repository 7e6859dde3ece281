//! The material data as used: the sizes (printed in Tables 4 and 7; Table 2 prints size
//! ranges) and Table 2's granule densities, read back from the presets.

use super::*;
use serde_json::Value;

/// The presets' sizes and densities, each an input read back (`identity`), and the two
/// sizes the paper prints for sodium benzoate.
pub(super) fn table2() -> Vec<RowSpec> {
    let data = [
        (
            1.8,
            "Table 7",
            "Table 7 prints d50 = 1.8 ± 0.05 mm (Table 2's range 1.6–1.9 mm); the preset's diameter, read back",
            1040.0,
        ),
        (
            2.3,
            "Table 7",
            "Table 7 prints d50 = 2.3 ± 0.12 mm (Table 2's range 2.1–2.5 mm); the preset's diameter, read back",
            1140.0,
        ),
        (
            1.4,
            "Table 7",
            "Table 7 prints d50 = 1.4 ± 0.05 mm (Table 2's range 1.2–1.7 mm); the preset's diameter, read back",
            1150.0,
        ),
        (
            1.39,
            "Table 4",
            "Table 4 prints d50 = 1390 ± 90 µm for the coarse fraction (Table 2's range 1.24–1.60 mm); the preset's diameter, read back",
            1440.0,
        ),
    ];
    let mut out = Vec::new();
    for ((id, name), (d, source, note, rho)) in PRESETS.iter().zip(data) {
        let get = |p: &str| ("GET", format!("/api/v1/materials/{id}"), Value::Null, p.to_string());
        let (m, r, b, p) = get("/diameter/value");
        out.push(row(
            &format!("table2-{id}-d50"),
            "Table 2",
            source,
            &format!("d50 of {name}, the preset's diameter"),
            "mm",
            d,
            0.0,
            IDENTITY,
            note,
            (m, &r, b, &p),
            milli,
        ));
        let (m, r, b, p) = get("/density/value");
        out.push(row(
            &format!("table2-{id}-density"),
            "Table 2",
            "Table 2",
            &format!("granule density of {name}, the preset's density"),
            "kg/m³",
            rho,
            0.0,
            IDENTITY,
            "Table 2's granule density, an input of every computation of this granule, read back",
            (m, &r, b, &p),
            same,
        ));
    }
    let (m, r, b, p) = (
        "GET",
        "/api/v1/materials/sodium_benzoate_coarse",
        Value::Null,
        "/diameter/value",
    );
    out.push(row(
        "table7-sodium-benzoate-d50",
        "Table 2",
        "Table 7 against Table 4",
        "d50 of sodium benzoate in Table 7 against the coarse fraction's of Table 4 (the preset's)",
        "mm",
        1.7,
        printed(1.7, 1),
        INCONSISTENT,
        "Table 7 prints d50 = 1.7 ± 0.11 mm for sodium benzoate, Table 4 prints 1390 ± 90 µm for the coarse fraction, and Table 2's range of that fraction (1.24–1.60 mm) excludes 1.7 mm; granulab's preset uses Table 4's 1.39 mm (shown), with which Table 3's k_pl,g and Table 4's p_F agree",
        (m, r, b, p),
        milli,
    ));
    out
}
