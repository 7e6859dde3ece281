//! When each frame of a user's film was taken: from a `frame_times_s` list, from a
//! `frame_index` list, from the numbers in the frames' file names (`frame_0025.png`), or,
//! failing all, from the order of upload (frame k at k/fps). Missing frames show as gaps
//! in the numbers and are reported; the fits use the true times, so a gap does not slip
//! the frames after it.

/// Where the frame times came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TimeSource {
    /// The order of upload: frame k at k/fps (a missing frame cannot be seen here, only
    /// in the fits' residuals).
    Order,
    /// The numbers in the file names, at 1/fps apart.
    FileNames,
    /// The `frame_index` list, at 1/fps apart.
    FrameIndex,
    /// The `frame_times_s` list.
    FrameTimes,
    /// The frame table's frame numbers, at 1/fps apart.
    Table,
}

impl TimeSource {
    /// In words, for the response.
    pub fn words(self) -> &'static str {
        match self {
            TimeSource::Order => {
                "the order of upload, at 1/fps apart (send frame_index or numbered file names to detect missing frames)"
            }
            TimeSource::FileNames => "the frame numbers in the file names, at 1/fps apart",
            TimeSource::FrameIndex => "the frame_index list, at 1/fps apart",
            TimeSource::FrameTimes => "the frame_times_s list",
            TimeSource::Table => "the frame table's frame numbers, at 1/fps apart",
        }
    }
}

/// Frame numbers and times of a film.
#[derive(Clone, Debug, PartialEq)]
pub struct Clock {
    /// Frame number of each frame in order.
    pub numbers: Vec<u64>,
    /// Time of each frame, s.
    pub times: Vec<f64>,
    /// Where they came from.
    pub source: TimeSource,
    /// Missing frames: (the number before the gap, how many are missing).
    pub gaps: Vec<(u64, u64)>,
}

/// Why the times could not be read: the field and the reason.
#[derive(Clone, Debug, PartialEq)]
pub struct ClockError {
    /// The JSON pointer of the field.
    pub field: &'static str,
    /// What is wrong, in words.
    pub message: String,
}

/// The number in a file name: the last run of digits of its stem (`film/frame_0025.png`
/// gives 25).
pub fn number_in_name(name: &str) -> Option<u64> {
    let stem = name.rsplit('/').next().unwrap_or(name);
    let stem = stem.rsplit_once('.').map_or(stem, |(s, _)| s);
    let digits: String = stem
        .chars()
        .rev()
        .skip_while(|c| !c.is_ascii_digit())
        .take_while(|c| c.is_ascii_digit())
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    if digits.is_empty() || digits.len() > 12 {
        return None;
    }
    digits.parse().ok()
}

fn gaps(numbers: &[u64]) -> Vec<(u64, u64)> {
    numbers
        .windows(2)
        .filter(|w| w[1] > w[0] + 1)
        .map(|w| (w[0], w[1] - w[0] - 1))
        .collect()
}

fn increasing(v: &[u64], field: &'static str, what: &str) -> Result<(), ClockError> {
    match v.windows(2).position(|w| w[1] <= w[0]) {
        None => Ok(()),
        Some(k) => Err(ClockError {
            field,
            message: format!(
                "{what} must increase from frame to frame: frame {} is numbered {} after {}",
                k + 1,
                v[k + 1],
                v[k]
            ),
        }),
    }
}

/// The clock of `count` frames at `fps`: from `times` (s), else `index`, else the numbers
/// of `names` (when every frame has one), else the order.
pub fn clock(
    count: usize,
    fps: f64,
    names: &[Option<u64>],
    index: Option<&[u64]>,
    times: Option<&[f64]>,
) -> Result<Clock, ClockError> {
    let len_err = |field: &'static str, n: usize| ClockError {
        field,
        message: format!("has {n} entries for a film of {count} frames; give one per frame, in order"),
    };
    if let Some(t) = times {
        if t.len() != count {
            return Err(len_err("/frame_times_s", t.len()));
        }
        if let Some(k) = t
            .windows(2)
            .position(|w| w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater))
        {
            return Err(ClockError {
                field: "/frame_times_s",
                message: format!(
                    "must increase: entry {} ({} s) does not follow {} s",
                    k + 1,
                    t[k + 1],
                    t[k]
                ),
            });
        }
        // numbers from the times at the stated fps, to show gaps
        let numbers: Vec<u64> = t.iter().map(|x| ((x - t[0]) * fps).round().max(0.0) as u64).collect();
        let g = gaps(&numbers);
        return Ok(Clock {
            numbers,
            times: t.to_vec(),
            source: TimeSource::FrameTimes,
            gaps: g,
        });
    }
    let (numbers, source) = match index {
        Some(i) if i.len() != count => return Err(len_err("/frame_index", i.len())),
        Some(i) => {
            increasing(i, "/frame_index", "frame_index")?;
            (i.to_vec(), TimeSource::FrameIndex)
        }
        None => match names.iter().copied().collect::<Option<Vec<u64>>>() {
            Some(n) if count > 1 && n.windows(2).all(|w| w[1] > w[0]) => (n, TimeSource::FileNames),
            _ => ((0..count as u64).collect(), TimeSource::Order),
        },
    };
    Ok(Clock {
        times: numbers.iter().map(|&n| n as f64 / fps).collect(),
        gaps: gaps(&numbers),
        numbers,
        source,
    })
}
