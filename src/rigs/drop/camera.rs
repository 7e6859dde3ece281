//! The rig's high-speed camera (4000 fps, 512 × 256 px, a granule bright on black):
//! frames rendered as 8-bit grayscale images with anti-aliased edges, motion blur over
//! the exposure, a marker on the granule for its rotation (Fig. 35) and seeded sensor
//! noise. Only the pixels around the granule are rendered for tracking (the rest of a
//! frame is black with noise, which the tracker's threshold rejects); whole frames are
//! rendered for images.

use crate::math::Real;

/// Grey level of the granule (of 255).
pub const GRANULE_LEVEL: Real = 220.0;
/// The marker's grey level relative to the granule: darker, yet above the tracker's
/// saturation level so that it does not bias the centroid.
pub const MARKER_RELATIVE_LEVEL: Real = 0.65;
/// Marker radius and the distance of its centre from the granule's, in granule radii.
pub const MARKER_RADIUS: Real = 0.22;
/// See [`MARKER_RADIUS`].
pub const MARKER_OFFSET: Real = 0.55;

/// The camera's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Frames per second.
    pub fps: Real,
    /// Frame width, px.
    pub width_px: u32,
    /// Frame height, px.
    pub height_px: u32,
    /// Size of a pixel in the object plane, m.
    pub pixel_size_m: Real,
    /// Image position (column, row) of the lab origin, the impact point on the plate,
    /// px; rows grow downwards.
    pub origin_px: [Real; 2],
    /// Exposure time, s (motion blur v·t_exp).
    pub exposure_s: Real,
    /// Standard deviation of the sensor noise, grey levels.
    pub noise: Real,
    /// Seed of the noise and of the trigger phase.
    pub seed: u64,
    /// Whether the granule carries a marker.
    pub marker: bool,
}

impl Default for Camera {
    /// The paper's camera: 4000 fps, 512 × 256 px; 60 µm per pixel (a field of view of
    /// 30.7 × 15.4 mm), the plate in the lower part of the frame, 10 µs exposure, sensor
    /// noise of 2 grey levels.
    fn default() -> Self {
        Camera {
            fps: 4000.0,
            width_px: 512,
            height_px: 256,
            pixel_size_m: 60e-6,
            origin_px: [256.0, 0.85 * 256.0],
            exposure_s: 1e-5,
            noise: 2.0,
            seed: 1,
            marker: true,
        }
    }
}

impl Camera {
    /// Image coordinates (column, row) of a lab point (x, z), px.
    pub fn to_image(&self, p: [Real; 2]) -> [Real; 2] {
        [
            self.origin_px[0] + p[0] / self.pixel_size_m,
            self.origin_px[1] - p[1] / self.pixel_size_m,
        ]
    }

    /// Lab point (x, z) of image coordinates, m.
    pub fn to_lab(&self, c: [Real; 2]) -> [Real; 2] {
        [
            (c[0] - self.origin_px[0]) * self.pixel_size_m,
            (self.origin_px[1] - c[1]) * self.pixel_size_m,
        ]
    }

    /// Whether a disc of radius `r` px at image point `c` lies wholly inside the frame.
    pub fn sees_whole(&self, c: [Real; 2], r: Real) -> bool {
        c[0] - r >= 0.0 && c[1] - r >= 0.0 && c[0] + r <= self.width_px as Real && c[1] + r <= self.height_px as Real
    }

    /// Whether any of it is in the frame.
    pub fn sees_part(&self, c: [Real; 2], r: Real) -> bool {
        c[0] + r > 0.0 && c[1] + r > 0.0 && c[0] - r < self.width_px as Real && c[1] - r < self.height_px as Real
    }
}

/// A grayscale image or a region of one: `pixels` row by row, the region's top-left
/// pixel at (`x0`, `y0`) of the frame.
#[derive(Clone, Debug, PartialEq)]
pub struct GrayImage {
    /// Column of the region's first pixel in the frame.
    pub x0: u32,
    /// Row of the region's first pixel in the frame.
    pub y0: u32,
    /// Width of the region, px.
    pub width: u32,
    /// Height of the region, px.
    pub height: u32,
    /// Width of the whole frame, px.
    pub frame_width: u32,
    /// Height of the whole frame, px.
    pub frame_height: u32,
    /// Grey levels.
    pub pixels: Vec<u8>,
}

impl GrayImage {
    /// Grey level at region pixel (i, j).
    pub fn at(&self, i: u32, j: u32) -> u8 {
        self.pixels[(j * self.width + i) as usize]
    }
}

/// Where the granule is during an exposure: image centre (px) and marker angle (rad,
/// counter-clockwise in the lab) at each sub-instant.
#[derive(Clone, Debug, PartialEq)]
pub struct Exposure {
    /// (column, row, angle) at equally spaced instants over the exposure.
    pub instants: Vec<(Real, Real, Real)>,
    /// Granule radius, px.
    pub radius_px: Real,
}

/// Render one frame: the whole frame (`roi` false) or the region around the granule.
pub fn render(camera: &Camera, exposure: &Exposure, frame_index: u64, marker: bool, roi: bool) -> GrayImage {
    let r = exposure.radius_px;
    let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) =
        (Real::INFINITY, Real::NEG_INFINITY, Real::INFINITY, Real::NEG_INFINITY);
    for (c, row, _) in &exposure.instants {
        x_lo = x_lo.min(*c);
        x_hi = x_hi.max(*c);
        y_lo = y_lo.min(*row);
        y_hi = y_hi.max(*row);
    }
    let (fw, fh) = (camera.width_px, camera.height_px);
    let (x0, x1, y0, y1) = if roi {
        let m = r + 2.0;
        (
            (x_lo - m).floor().clamp(0.0, fw as Real) as u32,
            (x_hi + m).ceil().clamp(0.0, fw as Real) as u32,
            (y_lo - m).floor().clamp(0.0, fh as Real) as u32,
            (y_hi + m).ceil().clamp(0.0, fh as Real) as u32,
        )
    } else {
        (0, fw, 0, fh)
    };
    let (w, h) = (x1.saturating_sub(x0), y1.saturating_sub(y0));
    let mut pixels = vec![0u8; (w * h) as usize];
    // noise: a function of the seed, the frame and the pixel, so that a region and the
    // whole frame agree pixel for pixel
    let frame_key = splitmix64(camera.seed ^ splitmix64(frame_index));
    let k = exposure.instants.len().max(1) as Real;
    let discs: Vec<Disc> = exposure
        .instants
        .iter()
        .map(|&(c, row, angle)| Disc {
            centre: [c, row],
            marker: marker.then(|| {
                [
                    c + MARKER_OFFSET * r * angle.cos(),
                    row - MARKER_OFFSET * r * angle.sin(),
                ]
            }),
        })
        .collect();
    for j in 0..h {
        for i in 0..w {
            let (px, py) = ((x0 + i) as Real + 0.5, (y0 + j) as Real + 0.5);
            let mut level = 0.0;
            for disc in &discs {
                level += pixel_level(px, py, disc, r);
            }
            let noise = if camera.noise > 0.0 {
                let key = frame_key ^ (((y0 + j) as u64) << 32 | (x0 + i) as u64);
                camera.noise * normal(splitmix64(key))
            } else {
                0.0
            };
            pixels[(j * w + i) as usize] = (level / k + noise + 0.5).clamp(0.0, 255.0) as u8;
        }
    }
    GrayImage {
        x0,
        y0,
        width: w,
        height: h,
        frame_width: fw,
        frame_height: fh,
        pixels,
    }
}

/// Grey level of the pixel centred at (px, py) for the granule at (c, row): the fraction
/// of the pixel the disc covers (the exact coverage of a unit square by the tangent
/// half-plane at the nearest edge point: exact for a straight edge, the disc's
/// curvature adds O(1/r²)), the marker likewise darker.
fn pixel_level(px: Real, py: Real, disc: &Disc, r: Real) -> Real {
    let (dx, dy) = (px - disc.centre[0], py - disc.centre[1]);
    let d2 = dx * dx + dy * dy;
    if d2 > (r + 0.75) * (r + 0.75) {
        return 0.0;
    }
    let cover = if r > 0.75 && d2 < (r - 0.75) * (r - 0.75) {
        1.0
    } else {
        let d = d2.sqrt();
        square_coverage(r - d, dx, dy, d)
    };
    let Some([mx, my]) = disc.marker else {
        return GRANULE_LEVEL * cover;
    };
    let mr = MARKER_RADIUS * r;
    let (ex, ey) = (px - mx, py - my);
    let dm2 = ex * ex + ey * ey;
    let spot = if dm2 > (mr + 0.75) * (mr + 0.75) {
        0.0
    } else if mr > 0.75 && dm2 < (mr - 0.75) * (mr - 0.75) {
        1.0
    } else {
        let dm = dm2.sqrt();
        square_coverage(mr - dm, ex, ey, dm)
    };
    GRANULE_LEVEL * (cover - (1.0 - MARKER_RELATIVE_LEVEL) * spot.min(cover))
}

/// The granule at one instant: its centre and its marker's, px.
struct Disc {
    centre: [Real; 2],
    marker: Option<[Real; 2]>,
}

/// Area of the unit pixel on the inner side of a straight edge at signed distance
/// `delta` from its centre, the edge's normal along (nx, ny)/|n|.
fn square_coverage(delta: Real, nx: Real, ny: Real, norm: Real) -> Real {
    if norm <= 0.0 {
        return (0.5 + delta).clamp(0.0, 1.0);
    }
    let (u, v) = ((nx / norm).abs(), (ny / norm).abs());
    let (a, b) = if u >= v { (u, v) } else { (v, u) };
    let w = 0.5 * (a + b);
    let x = delta.abs();
    let small = if x >= w {
        0.0
    } else if x <= 0.5 * (a - b) {
        0.5 - x / a
    } else {
        (w - x).powi(2) / (2.0 * a * b)
    };
    if delta >= 0.0 { 1.0 - small } else { small }
}

/// A deviate of zero mean and unit variance, nearly normal, from 64 random bits: the sum
/// of four uniform 16-bit draws (Irwin–Hall), cheap enough for every pixel.
fn normal(bits: u64) -> Real {
    let sum: Real = (0..4).map(|k| ((bits >> (16 * k)) & 0xFFFF) as Real / 65_536.0).sum();
    (sum - 2.0) * 3f64.sqrt()
}

/// SplitMix64 (Steele, Lea & Flood 2014): a seeded hash whose outputs pass as random
/// bits.
fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// PNG bytes of an image (8-bit grayscale).
pub fn encode_png(img: &GrayImage) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, img.width.max(1), img.height.max(1));
        enc.set_color(png::ColorType::Grayscale);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().expect("PNG header to memory");
        let data = if img.pixels.is_empty() {
            vec![0u8]
        } else {
            img.pixels.clone()
        };
        writer.write_image_data(&data).expect("PNG data to memory");
    }
    out
}

/// Why a PNG could not be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PngError {
    /// Not a PNG, or a damaged one: what is wrong, in words.
    #[error("{0}")]
    Unreadable(String),
    /// Larger than allowed.
    #[error("{0} × {1} px is larger than the {2} pixels allowed per frame")]
    TooLarge(u32, u32, u64),
}

/// A PNG decoding error in words (the decoder's own messages name its Rust types).
pub(crate) fn png_error_in_words(e: png::DecodingError) -> PngError {
    use png::DecodingError as D;
    let text = match e {
        D::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            "the PNG is cut short: its data ends before the image is complete".to_string()
        }
        D::IoError(_) => "the PNG could not be read".to_string(),
        D::Format(f) => {
            let m = f.to_string();
            // the chunk's four letters from "ChunkType { type: IHDR, critical: true, … }"
            let chunk = m
                .split("type: ")
                .nth(1)
                .map(|r| r.chars().take_while(|c| c.is_ascii_alphabetic()).collect::<String>());
            if m.starts_with("CRC error") {
                format!(
                    "the PNG is damaged: bad checksum in chunk {}",
                    chunk.unwrap_or_else(|| "?".into())
                )
            } else if m.starts_with("Invalid PNG signature") {
                "is not a PNG image (it does not begin with the PNG signature)".to_string()
            } else if m.starts_with("Corrupt deflate stream") {
                "the PNG is damaged: its compressed image data is corrupt".to_string()
            } else {
                // drop any "{ … }" of the decoder's types
                let mut plain = String::new();
                let mut depth = 0usize;
                for c in m.chars() {
                    match c {
                        '{' => depth += 1,
                        '}' => depth = depth.saturating_sub(1),
                        _ if depth == 0 => plain.push(c),
                        _ => {}
                    }
                }
                let plain = plain.replace("ChunkType", "chunk").replace("  ", " ");
                format!(
                    "the PNG is damaged: {}",
                    plain.trim().trim_end_matches('.').to_lowercase()
                )
            }
        }
        D::Parameter(_) => "the PNG could not be decoded".to_string(),
        D::LimitsExceeded => "the PNG needs more memory to decode than a frame may take".to_string(),
    };
    PngError::Unreadable(text)
}

/// Width and height of a PNG from its header (nothing decoded).
pub fn png_size(bytes: &[u8]) -> Result<(u32, u32), PngError> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let header = decoder.read_header_info().map_err(png_error_in_words)?;
    Ok((header.width, header.height))
}

/// Read a PNG as 8-bit grayscale (colour is converted by its luma, 16 bits are scaled).
pub fn decode_png(bytes: &[u8], max_pixels: u64) -> Result<GrayImage, PngError> {
    let mut decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::EXPAND | png::Transformations::STRIP_16);
    let header = decoder.read_header_info().map_err(png_error_in_words)?;
    let (w, h) = (header.width, header.height);
    if w as u64 * h as u64 > max_pixels {
        return Err(PngError::TooLarge(w, h, max_pixels));
    }
    let mut reader = decoder.read_info().map_err(png_error_in_words)?;
    let mut buf = vec![
        0;
        reader
            .output_buffer_size()
            .ok_or_else(|| PngError::Unreadable("the PNG's image is too large to decode".into()))?
    ];
    let info = reader.next_frame(&mut buf).map_err(png_error_in_words)?;
    let channels = info.color_type.samples();
    let data = &buf[..info.buffer_size()];
    let pixels: Vec<u8> = data
        .chunks(channels)
        .map(|px| match channels {
            1 | 2 => px[0],
            _ => (0.299 * px[0] as Real + 0.587 * px[1] as Real + 0.114 * px[2] as Real).round() as u8,
        })
        .collect();
    Ok(GrayImage {
        x0: 0,
        y0: 0,
        width: info.width,
        height: info.height,
        frame_width: info.width,
        frame_height: info.height,
        pixels,
    })
}
