//! Derailment criteria of the running vehicle.
//!
//! - Nadal (1908): a flange climbs when the ratio of lateral to vertical force of the
//!   rail on the wheel exceeds (tan δ − μ)/(1 + μ tan δ), δ the contact angle.
//! - Prud'homme (1970): the track shifts when the lateral force of a wheelset on the
//!   track exceeds 10 kN + P₀/3, P₀ the static axle load [N].
//! - EN 14363:2016 (5.6.2.2): Y/Q is judged as its sliding mean over 2 m of track,
//!   against 0.8 on curves of radius at least 250 m.

use std::collections::VecDeque;

/// Nadal's limit of Y/Q at contact angle δ [rad] and friction coefficient μ.
pub fn nadal(angle: f64, mu: f64) -> f64 {
    let t = angle.tan();
    (t - mu) / (1.0 + mu * t)
}

/// Prud'homme's limit of the track-shifting force [N] for the static axle load P₀ [N].
pub fn prudhomme(axle_load: f64) -> f64 {
    10e3 + axle_load / 3.0
}

/// The mean of a quantity over the last `length` metres travelled: its integral over
/// the distance, sampled at least every `spacing` metres (trapezoidal rule between
/// the updates), differenced over the window.
#[derive(Clone, Debug, PartialEq)]
pub struct SlidingMean {
    length: f64,
    spacing: f64,
    /// (station, integral up to it, value there), stations increasing.
    samples: VecDeque<[f64; 3]>,
}

impl SlidingMean {
    pub fn new(length: f64, spacing: f64) -> Self {
        SlidingMean { length, spacing, samples: VecDeque::new() }
    }

    /// Adds the value at station s (travel forwards; a station behind the last is ignored).
    pub fn update(&mut self, s: f64, value: f64) {
        let Some(&[s0, i0, v0]) = self.samples.back() else {
            self.samples.push_back([s, 0.0, value]);
            return;
        };
        if !(s > s0) {
            return;
        }
        let integral = i0 + 0.5 * (value + v0) * (s - s0);
        let n = self.samples.len();
        // The last sample moves on until it is `spacing` past the one before it.
        if n >= 2 && s0 - self.samples[n - 2][0] < self.spacing {
            self.samples[n - 1] = [s, integral, value];
        } else {
            self.samples.push_back([s, integral, value]);
        }
        while self.samples.len() > 2 && self.samples[1][0] <= s - self.length {
            self.samples.pop_front();
        }
    }

    /// The mean over the last `length` metres (over what was travelled when less).
    pub fn mean(&self) -> f64 {
        let (Some(first), Some(last)) = (self.samples.front(), self.samples.back()) else { return 0.0 };
        let span = last[0] - first[0];
        if span <= 0.0 {
            return last[2];
        }
        let start = (last[0] - self.length).max(first[0]);
        // The integral at the window's start, linear between the first two samples.
        let at_start = match self.samples.get(1) {
            Some(second) if start > first[0] => {
                let t = (start - first[0]) / (second[0] - first[0]);
                first[1] + t * (second[1] - first[1])
            }
            _ => first[1],
        };
        (last[1] - at_start) / (last[0] - start)
    }

    /// The samples as numbers, for the FMU state.
    pub fn to_vec(&self) -> Vec<f64> {
        self.samples.iter().flatten().copied().collect()
    }

    /// Restores what [`Self::to_vec`] gave; None when the numbers are not samples.
    pub fn from_slice(length: f64, spacing: f64, v: &[f64]) -> Option<Self> {
        if !v.len().is_multiple_of(3) || !v.iter().all(|x| x.is_finite()) {
            return None;
        }
        let samples: VecDeque<[f64; 3]> = v.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        if samples.iter().zip(samples.iter().skip(1)).any(|(a, b)| !(b[0] > a[0])) {
            return None;
        }
        Some(SlidingMean { length, spacing, samples })
    }

    /// The most samples a window holds.
    pub fn capacity(length: f64, spacing: f64) -> usize {
        (length / spacing).ceil() as usize + 3
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nadal_and_prudhomme_match_the_classical_values() {
        // formulas.md: δ = 70°, μ = 0.36 → 1.200; δ = 75°, μ = 0.5 → 1.128.
        assert!((nadal(70f64.to_radians(), 0.36) - 1.200).abs() < 5e-4);
        assert!((nadal(75f64.to_radians(), 0.5) - 1.128).abs() < 5e-4);
        assert_eq!(prudhomme(90e3), 40e3);
    }

    /// A sine of 4 m wavelength averages to zero over 2 m only where the window holds a
    /// half-wave pair symmetric about zero; a linear ramp's mean is its value at the
    /// window's middle; both exact within the trapezoidal rule's error.
    #[test]
    fn sliding_mean_over_two_metres() {
        let mut m = SlidingMean::new(2.0, 0.02);
        let mut s = 0.0;
        while s < 10.0 {
            m.update(s, 0.3 * s);
            s += 0.003;
        }
        let last = s - 0.003;
        // The integral is linear between samples 2 cm apart: an error of slope·(0.02)²/8 over 2 m.
        assert!((m.mean() - 0.3 * (last - 1.0)).abs() < 0.3 * 4e-4 / 8.0 / 2.0 + 1e-12, "{}", m.mean());
        assert!(m.samples.len() <= SlidingMean::capacity(2.0, 0.02));
        let mut m = SlidingMean::new(2.0, 0.02);
        let k = 2.0 * std::f64::consts::PI / 4.0;
        let mut s = 0.0;
        while s <= 7.0 + 1e-12 {
            m.update(s, (k * s).sin());
            s += 0.001;
        }
        // Window [5, 7]: ∫ sin = (cos 5k − cos 7k)/k over 2 m.
        let exact = ((k * 5.0).cos() - (k * 7.0).cos()) / k / 2.0;
        assert!((m.mean() - exact).abs() < 1e-5, "{} vs {exact}", m.mean());
        let restored = SlidingMean::from_slice(2.0, 0.02, &m.to_vec()).unwrap();
        assert_eq!(restored, m);
    }
}
