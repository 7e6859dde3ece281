//! The frames of a user's film, unpacked, decoded and tracked one at a time inside the
//! computation pool, under the request's deadline and under per-request budgets of
//! unzipped bytes and decoded pixels (summed over every part): a film is never held
//! decoded, so one request's memory is its body plus one frame's.

use super::error::{ApiError, excerpt};
use crate::rigs::drop::camera::{GrayImage, PngError, decode_png, png_size};
use crate::rigs::drop::film::{FilmGeometry, Tracked, Tracker};
use axum::body::Bytes;
use axum::http::StatusCode;
use std::time::Instant;

/// Most frames of a film.
pub const MAX_FILM_FRAMES: usize = 4000;
/// Largest frame, pixels.
pub const MAX_FILM_FRAME_PIXELS: u64 = 4_194_304;
/// Most pixels one request may decode, over all its frames (a PNG compresses black
/// frames a thousandfold: the body limit alone does not bound the work).
pub const MAX_FILM_PIXELS: u64 = 268_435_456;
/// Most bytes one request may unpack from its ZIPs, over all of them.
pub const MAX_UNZIPPED_BYTES: u64 = 268_435_456;
/// Largest entry of a ZIP once unpacked, bytes (a 4 Mpx frame as 16-bit RGBA is 32 MiB).
pub const MAX_ENTRY_BYTES: u64 = 33_554_432;

/// A file part of the body, in the order sent.
pub enum FilePart {
    /// One PNG frame (`frame`).
    Png(Bytes),
    /// A ZIP of PNG frames, taken in the order of their names (`frames_zip`).
    Zip(Bytes),
}

/// The request's budgets and the tracking so far.
struct Run<'a> {
    g: &'a FilmGeometry,
    deadline: Instant,
    tracker: Tracker,
    pixels_left: u64,
    unzipped_left: u64,
    zips: usize,
}

impl Run<'_> {
    fn out_of_time(&self) -> Result<(), ApiError> {
        if Instant::now() < self.deadline && !crate::numerics::budget::cancelled() {
            return Ok(());
        }
        Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "Too large",
            format!(
                "decoding and tracking the film ran out of the time budget after {} frames; send fewer or smaller frames",
                self.tracker.pushed()
            ),
        ))
    }

    /// Decode and track one PNG (`field` names its part).
    fn frame(&mut self, png: &[u8], field: &str, name: &str) -> Result<(), ApiError> {
        self.out_of_time()?;
        let k = self.tracker.pushed();
        if k as usize >= MAX_FILM_FRAMES {
            return Err(ApiError::field(
                field,
                format!("a film has at most {MAX_FILM_FRAMES} frames"),
            ));
        }
        let bad = |e: PngError| ApiError::field(field, format!("frame {k}{name}: {e}"));
        let (w, h) = png_size(png).map_err(bad)?;
        let pixels = w as u64 * h as u64;
        if pixels <= MAX_FILM_FRAME_PIXELS && pixels > self.pixels_left {
            return Err(ApiError::field(
                field,
                format!(
                    "frame {k}{name} ({w} × {h} px) would take the film past {MAX_FILM_PIXELS} decoded pixels ({} Mpx), the most one request may decode; send fewer or smaller frames",
                    MAX_FILM_PIXELS >> 20
                ),
            ));
        }
        let img: GrayImage = decode_png(png, MAX_FILM_FRAME_PIXELS).map_err(bad)?;
        self.pixels_left -= img.pixels.len() as u64;
        self.tracker.push(&img, self.g);
        Ok(())
    }

    /// Unpack the PNGs of a ZIP one at a time, in the order of their names.
    fn zip(&mut self, bytes: &[u8]) -> Result<(), ApiError> {
        self.zips += 1;
        let field = "/frames_zip";
        let bad = |m: String| ApiError::field(field, m);
        if let Some(n) = zip_entries(bytes)
            && n > 2 * MAX_FILM_FRAMES as u64
        {
            return Err(bad(format!(
                "holds {n} entries; a film has at most {MAX_FILM_FRAMES} frames"
            )));
        }
        let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes))
            .map_err(|e| bad(format!("is not a readable ZIP ({})", zip_words(&e))))?;
        let mut names: Vec<String> = archive
            .file_names()
            .filter_map(|n| n.ok().map(|n| n.to_string()))
            .filter(|n| n.to_lowercase().ends_with(".png"))
            .collect();
        names.sort();
        for n in names {
            self.out_of_time()?;
            let shown = format!(" ({})", excerpt(&n));
            let entry = archive
                .by_name(&n)
                .map_err(|e| bad(format!("entry{shown}: {}", zip_words(&e))))?;
            let cap = MAX_ENTRY_BYTES.min(self.unzipped_left);
            let mut buf = Vec::with_capacity(entry.size().min(cap) as usize);
            let read = std::io::Read::read_to_end(&mut std::io::Read::take(entry, cap + 1), &mut buf)
                .map_err(|_| bad(format!("entry{shown} cannot be unpacked: the ZIP is damaged")))?
                as u64;
            if read > MAX_ENTRY_BYTES {
                return Err(bad(format!(
                    "entry{shown} unpacks to more than {} MiB, more than a frame can be",
                    MAX_ENTRY_BYTES >> 20
                )));
            }
            if read > self.unzipped_left {
                return Err(bad(format!(
                    "the ZIPs of this request unpack to more than {} MiB in all, the most one request may unpack",
                    MAX_UNZIPPED_BYTES >> 20
                )));
            }
            self.unzipped_left -= read;
            self.frame(&buf, field, &shown)?;
        }
        Ok(())
    }
}

/// The entry count of a ZIP's end-of-central-directory record (read before the
/// directory itself, whose every entry costs memory).
fn zip_entries(bytes: &[u8]) -> Option<u64> {
    let tail = &bytes[bytes.len().saturating_sub(22 + 65_535)..];
    let at = tail.windows(4).rposition(|w| w == [0x50, 0x4b, 0x05, 0x06])?;
    let rec = tail.get(at..at + 22)?;
    Some(u16::from_le_bytes([rec[10], rec[11]]) as u64)
}

/// A ZIP error in words.
fn zip_words(e: &zip::result::ZipError) -> String {
    use zip::result::ZipError as Z;
    match e {
        Z::UnsupportedArchive(_) => "its compression or encryption is not supported; use plain deflate".into(),
        Z::FileNotFound => "an entry is missing".into(),
        _ => "the archive is damaged or cut short".into(),
    }
}

/// Decode and track every frame of `parts`, in order: what tracking found and the
/// source in words.
pub fn track_parts(parts: &[FilePart], g: &FilmGeometry, deadline: Instant) -> Result<(Tracked, String), ApiError> {
    let mut run = Run {
        g,
        deadline,
        tracker: Tracker::default(),
        pixels_left: MAX_FILM_PIXELS,
        unzipped_left: MAX_UNZIPPED_BYTES,
        zips: 0,
    };
    let mut direct = 0usize;
    for part in parts {
        match part {
            FilePart::Png(png) => {
                direct += 1;
                run.frame(png, &format!("/frame/{}", direct - 1), "")?;
            }
            FilePart::Zip(z) => run.zip(z)?,
        }
    }
    let n = run.tracker.pushed();
    if n == 0 {
        return Err(ApiError::field(
            "/frames_zip",
            "holds no PNG frames (entries named *.png)",
        ));
    }
    let source = match run.zips {
        0 => format!("{n} PNG frames"),
        1 => format!("{n} PNG frames (from a ZIP)"),
        z => format!("{n} PNG frames (from {z} ZIPs)"),
    };
    Ok((run.tracker.finish(0), source))
}
