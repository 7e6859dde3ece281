//! The frames of a user's film, unpacked, decoded and tracked one at a time inside the
//! computation pool, under the request's deadline and under per-request budgets of
//! unzipped bytes and decoded pixels (summed over every part, the background's samples
//! included): a film is never held decoded, so one request's memory is its body, the
//! background's samples (at most 32 MiB) and one frame.

use super::error::{ApiError, excerpt};
use crate::rigs::drop::camera::{PngError, png_size};
use crate::rigs::drop::film::times::{Clock, clock, number_in_name};
use crate::rigs::drop::film::{FilmGeometry, FilmTracker, Tracked};
use crate::rigs::drop::tracking::background::sample_indices;
use crate::rigs::drop::tracking::levels::{Levels, decode_levels};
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
    /// One PNG frame (`frame`) and its file name.
    Png(Bytes, Option<String>),
    /// A ZIP of PNG frames, taken in the order of their names (`frames_zip`).
    Zip(Bytes),
}

/// One frame of the film: where its PNG is.
struct Entry {
    /// The part it is in.
    part: usize,
    /// Its name in the ZIP (None: a PNG part).
    zip_name: Option<String>,
    /// The field to blame.
    field: String,
    /// How it is named in messages (" (name)" or "").
    shown: String,
    /// The frame number in its name.
    number: Option<u64>,
}

/// A ZIP of the body, open.
type Archive<'a> = zip::ZipArchive<std::io::Cursor<&'a [u8]>>;

/// The request's budgets.
struct Run<'a> {
    parts: &'a [FilePart],
    zips: Vec<Option<Archive<'a>>>,
    deadline: Instant,
    pixels_left: u64,
    unzipped_left: u64,
    done: usize,
}

impl<'a> Run<'a> {
    fn out_of_time(&self) -> Result<(), ApiError> {
        if Instant::now() < self.deadline && !crate::numerics::budget::cancelled() {
            return Ok(());
        }
        Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "Too large",
            format!(
                "decoding and tracking the film ran out of the time budget after {} frames; send fewer or smaller frames",
                self.done
            ),
        ))
    }

    /// The PNG bytes of an entry (unpacked from its ZIP, within the budgets).
    fn bytes(&mut self, e: &Entry) -> Result<std::borrow::Cow<'a, [u8]>, ApiError> {
        let Some(name) = &e.zip_name else {
            let parts: &'a [FilePart] = self.parts;
            let FilePart::Png(b, _) = &parts[e.part] else {
                unreachable!("a PNG entry of a PNG part")
            };
            return Ok(std::borrow::Cow::Borrowed(&b[..]));
        };
        let bad = |m: String| ApiError::field(e.field.clone(), m);
        let shown = &e.shown;
        let Some(archive) = self.zips[e.part].as_mut() else {
            unreachable!("a ZIP entry of a ZIP part")
        };
        let entry = archive
            .by_name(name)
            .map_err(|z| bad(format!("entry{shown}: {}", zip_words(&z))))?;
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
        Ok(std::borrow::Cow::Owned(buf))
    }

    /// Decode frame `k` (entry `e`), checked against the film's frame size.
    fn decode(&mut self, k: usize, e: &Entry, size: Option<(u32, u32)>) -> Result<Levels, ApiError> {
        self.out_of_time()?;
        let png = self.bytes(e)?;
        let name = &e.shown;
        let bad = |err: PngError| ApiError::field(e.field.clone(), format!("frame {k}{name}: {err}"));
        let (w, h) = png_size(&png).map_err(bad)?;
        if let Some((fw, fh)) = size
            && (w, h) != (fw, fh)
        {
            return Err(ApiError::field(
                e.field.clone(),
                format!(
                    "frame {k}{name} is {w} × {h} px, but the film's first frame is {fw} × {fh} px; every frame of a film must be of one size"
                ),
            ));
        }
        let pixels = w as u64 * h as u64;
        if pixels <= MAX_FILM_FRAME_PIXELS && pixels > self.pixels_left {
            return Err(ApiError::field(
                e.field.clone(),
                format!(
                    "frame {k}{name} ({w} × {h} px) would take the film past {MAX_FILM_PIXELS} decoded pixels ({} Mpx), the most one request may decode; send fewer or smaller frames",
                    MAX_FILM_PIXELS >> 20
                ),
            ));
        }
        let img = decode_levels(&png, MAX_FILM_FRAME_PIXELS).map_err(bad)?;
        self.pixels_left -= img.pixels.len() as u64;
        Ok(img)
    }
}

/// The PNG entries of a ZIP, in the order of the frame numbers in their names when every
/// name has one, else of their names.
fn zip_names(bytes: &[u8]) -> Result<(Archive<'_>, Vec<String>), ApiError> {
    let bad = |m: String| ApiError::field("/frames_zip", m);
    if let Some(n) = zip_entries(bytes)
        && n > 2 * MAX_FILM_FRAMES as u64
    {
        return Err(bad(format!(
            "holds {n} entries; a film has at most {MAX_FILM_FRAMES} frames"
        )));
    }
    let archive = zip::ZipArchive::new(std::io::Cursor::new(bytes))
        .map_err(|e| bad(format!("is not a readable ZIP ({})", zip_words(&e))))?;
    let mut names: Vec<String> = archive
        .file_names()
        .filter_map(|n| n.ok().map(|n| n.to_string()))
        .filter(|n| n.to_lowercase().ends_with(".png"))
        .collect();
    if names.is_empty() {
        return Err(bad("holds no PNG frames (entries named *.png)".into()));
    }
    if names.iter().all(|n| number_in_name(n).is_some()) {
        names.sort_by_key(|n| (number_in_name(n), n.clone()));
    } else {
        names.sort();
    }
    Ok((archive, names))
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

/// The frames' times as the user stated them.
pub struct Timing<'a> {
    /// `frame_index`.
    pub index: Option<&'a [u64]>,
    /// `frame_times_s`.
    pub times: Option<&'a [f64]>,
}

/// Decode and track every frame of `parts`, in order, against a background modelled from
/// frames spread over the film: what tracking found, the clock and the source in words.
pub fn track_parts(
    parts: &[FilePart],
    g: &FilmGeometry,
    timing: Timing,
    deadline: Instant,
) -> Result<(Tracked, Clock, String), ApiError> {
    let mut run = Run {
        parts,
        zips: Vec::new(),
        deadline,
        pixels_left: MAX_FILM_PIXELS,
        unzipped_left: MAX_UNZIPPED_BYTES,
        done: 0,
    };
    let mut entries = Vec::new();
    let (mut direct, mut zips) = (0usize, 0usize);
    for (p, part) in parts.iter().enumerate() {
        match part {
            FilePart::Png(_, name) => {
                direct += 1;
                entries.push(Entry {
                    part: p,
                    zip_name: None,
                    field: format!("/frame/{}", direct - 1),
                    shown: String::new(),
                    number: name.as_deref().and_then(number_in_name),
                });
                run.zips.push(None);
            }
            FilePart::Zip(z) => {
                zips += 1;
                let (archive, names) = zip_names(z)?;
                for n in names {
                    entries.push(Entry {
                        part: p,
                        field: "/frames_zip".into(),
                        shown: format!(" ({})", excerpt(&n)),
                        number: number_in_name(&n),
                        zip_name: Some(n),
                    });
                }
                run.zips.push(Some(archive));
            }
        }
        if entries.len() > MAX_FILM_FRAMES {
            return Err(ApiError::field(
                entries[MAX_FILM_FRAMES].field.clone(),
                format!("a film has at most {MAX_FILM_FRAMES} frames"),
            ));
        }
    }
    let names: Vec<Option<u64>> = entries.iter().map(|e| e.number).collect();
    let clock = clock(entries.len(), g.fps, &names, timing.index, timing.times)
        .map_err(|e| ApiError::field(e.field, e.message))?;
    // every frame is of the first's size: the film's pixels are known before decoding
    let first = run.decode(0, &entries[0], None)?;
    let size = Some((first.width, first.height));
    let per = first.width as u64 * first.height as u64;
    if let Some(k) = (1..entries.len()).find(|&k| (k as u64 + 1) * per > MAX_FILM_PIXELS) {
        return Err(ApiError::field(
            entries[k].field.clone(),
            format!(
                "frame {k}{} ({} × {} px) would take the film past {MAX_FILM_PIXELS} decoded pixels ({} Mpx), the most one request may decode; send fewer or smaller frames",
                entries[k].shown,
                first.width,
                first.height,
                MAX_FILM_PIXELS >> 20
            ),
        ));
    }
    // the background from frames spread over the film, each decoded once and kept for
    // its turn
    let picks = sample_indices(entries.len(), per);
    let mut samples = Vec::with_capacity(picks.len());
    for &k in &picks {
        samples.push(if k == 0 {
            first.clone()
        } else {
            run.decode(k, &entries[k], size)?
        });
    }
    let mut tracker = FilmTracker::new(&samples, g);
    let mut first = Some(first);
    for (k, e) in entries.iter().enumerate() {
        let img = match picks.iter().position(|&p| p == k) {
            Some(at) => std::mem::replace(&mut samples[at], Levels::empty()),
            None if k == 0 => first.take().unwrap_or_else(Levels::empty),
            None => run.decode(k, e, size)?,
        };
        tracker.push(&img, clock.numbers[k], clock.times[k]);
        run.done += 1;
    }
    let n = entries.len();
    let source = match zips {
        0 => format!("{n} PNG frames"),
        1 => format!("{n} PNG frames (from a ZIP)"),
        z => format!("{n} PNG frames (from {z} ZIPs)"),
    };
    Ok((tracker.finish(), clock, source))
}
