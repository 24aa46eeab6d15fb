//! Physical constants, each defined once for the whole engine.

/// Standard acceleration of gravity g_n = 9.80665 m/s², as declared by the 3rd
/// General Conference on Weights and Measures (CGPM 1901, 980.665 cm/s²). Every
/// model (track, wheelset, vehicle, catenary) uses this value.
pub const GRAVITY: f64 = 9.80665;
