//! Work-precision sweeps (filled below).
