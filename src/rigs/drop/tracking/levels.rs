//! A user's frame at its own bit depth: grey levels as stored (8 bits, or 16 bits holding
//! 10, 12, 14 or 16 significant bits), colour converted by its luma. Nothing is scaled:
//! the tracker works in the film's own levels, so a 12-bit film in a 16-bit PNG keeps
//! every one of its 4096 levels.

use crate::rigs::drop::camera::{PngError, png_error_in_words};

/// A decoded frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Levels {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// Grey levels, row by row.
    pub pixels: Vec<u16>,
    /// Bits per sample of the PNG (8 or 16; 1, 2 and 4 are expanded to 8).
    pub png_bits: u8,
    /// Significant bits the PNG declares (its sBIT chunk), if it does.
    pub significant_bits: Option<u8>,
}

impl Levels {
    /// A frame of no pixels (a placeholder).
    pub fn empty() -> Levels {
        Levels {
            width: 0,
            height: 0,
            pixels: Vec::new(),
            png_bits: 8,
            significant_bits: None,
        }
    }

    /// Level at (i, j).
    pub fn at(&self, i: u32, j: u32) -> u16 {
        self.pixels[(j * self.width + i) as usize]
    }
}

/// Read a PNG at its bit depth; refused past `max_pixels`.
pub fn decode_levels(bytes: &[u8], max_pixels: u64) -> Result<Levels, PngError> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND);
    let header = decoder.read_header_info().map_err(png_error_in_words)?;
    let (w, h) = (header.width, header.height);
    if w as u64 * h as u64 > max_pixels {
        return Err(PngError::TooLarge(w, h, max_pixels));
    }
    let mut reader = decoder.read_info().map_err(png_error_in_words)?;
    let significant_bits = reader.info().sbit.as_ref().and_then(|s| s.first().copied());
    let size = reader
        .output_buffer_size()
        .ok_or_else(|| PngError::Unreadable("the PNG's image is too large to decode".into()))?;
    let mut buf = vec![0; size];
    let info = reader.next_frame(&mut buf).map_err(png_error_in_words)?;
    let wide = info.bit_depth == png::BitDepth::Sixteen;
    let channels = info.color_type.samples();
    let bytes_per = if wide { 2 } else { 1 };
    let data = &buf[..info.buffer_size()];
    let sample = |px: &[u8], c: usize| -> f64 {
        if wide {
            u16::from_be_bytes([px[2 * c], px[2 * c + 1]]) as f64
        } else {
            px[c] as f64
        }
    };
    let pixels = data
        .chunks(channels * bytes_per)
        .map(|px| match channels {
            1 | 2 => sample(px, 0) as u16,
            _ => (0.299 * sample(px, 0) + 0.587 * sample(px, 1) + 0.114 * sample(px, 2)).round() as u16,
        })
        .collect();
    Ok(Levels {
        width: info.width,
        height: info.height,
        pixels,
        png_bits: if wide { 16 } else { 8 },
        significant_bits,
    })
}

/// The bit depth a film's data uses, in words, from its PNGs' depth, their sBIT and the
/// highest level seen: "8-bit", "12-bit data in 16-bit PNGs (levels up to 4095)", ….
pub fn depth_in_words(png_bits: u8, significant_bits: Option<u8>, max_level: u16) -> String {
    if png_bits == 8 {
        return "8-bit PNGs".into();
    }
    let used = significant_bits.unwrap_or(match max_level {
        0..=1023 => 10,
        1024..=4095 => 12,
        4096..=16383 => 14,
        _ => 16,
    });
    if used >= 16 {
        "16-bit PNGs (levels up to 65535)".into()
    } else {
        let how = if significant_bits.is_some() {
            "as their sBIT chunk declares"
        } else {
            "judged from the highest level in the film"
        };
        format!(
            "{used}-bit data in 16-bit PNGs (levels up to {}, {how}), tracked at full depth",
            (1u32 << used) - 1
        )
    }
}
