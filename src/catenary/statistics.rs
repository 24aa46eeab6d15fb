//! The statistics of the contact force that EN 50318 compares: mean, standard
//! deviation, actual maximum and minimum, statistical maximum and minimum
//! (mean ± 3σ) of the contact force low-pass filtered to 0–20 Hz, the percentage of
//! contact loss, and the largest uplift of the contact wire at a support, all over
//! the evaluation section.
//!
//! # The filter
//! EN 50318 evaluates the contact force low-pass filtered at 20 Hz. An FMU sees the
//! signal one sample at a time and reports running statistics, so the filter is
//! causal: a 4th-order Butterworth (maximally flat pass band: below 10 Hz, where
//! most of the contact force's energy lies — the span-passing frequency and its
//! first harmonics, 1–6 Hz at 250–300 km/h on 55–60 m spans — its gain differs from
//! 1 by under 0.4 %), as two biquads from the bilinear transform with the cut-off
//! pre-warped so that the gain at 20 Hz is exactly −3 dB. The statistics above do
//! not depend on the signal's phase, only its time shift (the group delay, about
//! 21 ms at low frequency) moves the evaluation window by ~1.7 m at 300 km/h; the
//! filter starts in steady state on its first sample so that no start-up transient
//! enters (and the standard's run-in spans lie before the evaluation section anyway).

/// One second-order section, direct form II transposed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
    s: [f64; 2],
}

impl Biquad {
    /// Low-pass section with quality factor `q`, pre-warped analogue cut-off
    /// `k = tan(π fc / fs)`.
    fn lowpass(k: f64, q: f64) -> Self {
        let norm = 1.0 / (1.0 + k / q + k * k);
        let b0 = k * k * norm;
        Biquad { b: [b0, 2.0 * b0, b0], a: [2.0 * (k * k - 1.0) * norm, (1.0 - k / q + k * k) * norm], s: [0.0; 2] }
    }

    fn process(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s[0];
        self.s[0] = self.b[1] * x - self.a[0] * y + self.s[1];
        self.s[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    /// Sets the state that a constant input `x` would have left (unit DC gain).
    fn settle(&mut self, x: f64) {
        // With y = x in steady state: s1 = (b2 − a1) x, s0 = (b1 − a0) x + s1.
        self.s[1] = (self.b[2] - self.a[1]) * x;
        self.s[0] = (self.b[1] - self.a[0]) * x + self.s[1];
    }
}

/// A causal 4th-order Butterworth low-pass filter at a fixed sampling rate.
#[derive(Clone, Debug, PartialEq)]
pub struct Butterworth4 {
    sections: [Biquad; 2],
    started: bool,
}

impl Butterworth4 {
    /// Cut-off `fc` [Hz] for samples `dt` [s] apart; needs fc < 1/(2 dt).
    pub fn new(fc: f64, dt: f64) -> Result<Self, String> {
        let fs = 1.0 / dt;
        if !(fc > 0.0 && fc < 0.5 * fs) {
            return Err(format!("a {fc} Hz low-pass needs a step under {} s (got {dt} s)", 0.5 / fc));
        }
        let k = (std::f64::consts::PI * fc / fs).tan();
        // The poles of the 4th-order Butterworth: Q = 1/(2 cos(π/8)), 1/(2 cos(3π/8)).
        let q1 = 1.0 / (2.0 * (std::f64::consts::PI / 8.0).cos());
        let q2 = 1.0 / (2.0 * (3.0 * std::f64::consts::PI / 8.0).cos());
        Ok(Butterworth4 { sections: [Biquad::lowpass(k, q1), Biquad::lowpass(k, q2)], started: false })
    }

    pub fn process(&mut self, x: f64) -> f64 {
        if !self.started {
            self.sections.iter_mut().for_each(|s| s.settle(x));
            self.started = true;
        }
        self.sections.iter_mut().fold(x, |y, s| s.process(y))
    }

    /// Starts the filter at rest at the input `x` (its output then `x`), as if `x`
    /// had been its input for ever.
    pub fn start_at(&mut self, x: f64) {
        self.sections.iter_mut().for_each(|s| s.settle(x));
        self.started = true;
    }

    fn state(&self) -> [f64; 5] {
        let [a, b] = &self.sections;
        [a.s[0], a.s[1], b.s[0], b.s[1], if self.started { 1.0 } else { 0.0 }]
    }

    fn set_state(&mut self, s: &[f64]) {
        self.sections[0].s = [s[0], s[1]];
        self.sections[1].s = [s[2], s[3]];
        self.started = s[4] != 0.0;
    }
}

/// Running statistics of the filtered contact force over the evaluation section.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactStatistics {
    filter: Butterworth4,
    /// Sampling interval of the filter and the statistics [s].
    dt: f64,
    /// Time since the last sample [s], for [`Self::push_step`].
    phase: f64,
    /// Evaluation section [m] along the line.
    section: (f64, f64),
    /// Welford's running mean and sum of squared deviations (numerically stable).
    n: u64,
    mean: f64,
    m2: f64,
    max: f64,
    min: f64,
    lost: u64,
    support_uplift_max: f64,
    /// The last filtered force (the FMU's output follows it outside the section too).
    pub filtered: f64,
}

/// What the FMU reports.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Summary {
    pub mean: f64,
    pub std: f64,
    pub max: f64,
    pub min: f64,
    pub stat_max: f64,
    pub stat_min: f64,
    pub loss_percent: f64,
    pub support_uplift_max: f64,
    /// Samples in the evaluation section so far.
    pub samples: u64,
}

impl ContactStatistics {
    /// Statistics sampled every `dt` [s] over the section `[start, end]` [m].
    pub fn new(dt: f64, section: (f64, f64)) -> Result<Self, String> {
        Ok(ContactStatistics {
            filter: Butterworth4::new(20.0, dt)?,
            dt,
            phase: 0.0,
            section,
            n: 0,
            mean: 0.0,
            m2: 0.0,
            max: f64::NEG_INFINITY,
            min: f64::INFINITY,
            lost: 0,
            support_uplift_max: 0.0,
            filtered: 0.0,
        })
    }

    /// Starts the filter at the static contact force `force` [N] of the start (so that
    /// the filtered force starts at the force, not at 0).
    pub fn start_at(&mut self, force: f64) {
        self.filter.start_at(force);
        self.filtered = force;
    }

    /// One sample: the contact force `force` [N] (unfiltered) with the contact point at
    /// `x` [m], `lost` when the pan-head has left the wire. Every sample is filtered
    /// (the filter needs the run-in); only those inside the section are counted.
    pub fn push(&mut self, x: f64, force: f64, lost: bool) {
        let y = self.filter.process(force);
        self.filtered = y;
        if x < self.section.0 || x > self.section.1 {
            return;
        }
        self.n += 1;
        let d = y - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (y - self.mean);
        self.max = self.max.max(y);
        self.min = self.min.min(y);
        if lost {
            self.lost += 1;
        }
    }

    /// The contact force over an integration step of `h` [s] that moved the contact
    /// point from `x0` to `x1` [m] and the force from `f0` to `f1` [N], both taken as
    /// linear in time over the step, sampled at the fixed interval `dt` of
    /// [`Self::new`]: a sample falls wherever the time since the last one reaches
    /// `dt`. A step of `dt` ends on a sample (its end values as they are, the same as
    /// [`Self::push`]); other steps (an FMU's substeps of a communication step that
    /// is no multiple of its solver step) are resampled, so that the filter, designed
    /// for `dt`, and the statistics, which weigh every sample alike, see the same
    /// uniform sampling at any step. `lost` tells from a force whether the pan-head
    /// has left the wire.
    pub fn push_step(&mut self, h: f64, (x0, f0): (f64, f64), (x1, f1): (f64, f64), lost: impl Fn(f64) -> bool) {
        // Within this of a step's end a sample is the end itself, so that rounding in
        // the sum of the steps never splits a sample off a step of exactly `dt`.
        let tol = 1e-9 * self.dt;
        // Time of the next sample from the start of the step.
        let mut s = self.dt - self.phase;
        loop {
            if s > h + tol {
                // The last sample was at s − dt (before the step when negative).
                self.phase = h - (s - self.dt);
                return;
            }
            if s >= h - tol {
                self.push(x1, f1, lost(f1));
                self.phase = 0.0;
                return;
            }
            let w = s / h;
            let f = f0 + (f1 - f0) * w;
            self.push(x0 + (x1 - x0) * w, f, lost(f));
            s += self.dt;
        }
    }

    /// Records the vertical displacement [m] of the contact wire at a support that
    /// lies in the evaluation section (the caller picks the supports).
    pub fn push_support_uplift(&mut self, uplift: f64) {
        self.support_uplift_max = self.support_uplift_max.max(uplift);
    }

    pub fn summary(&self) -> Summary {
        if self.n == 0 {
            return Summary { support_uplift_max: self.support_uplift_max, ..Summary::default() };
        }
        // Population standard deviation: the statistics describe this signal, not a
        // sample of a larger one (and n is in the thousands).
        let std = (self.m2 / self.n as f64).sqrt();
        Summary {
            mean: self.mean,
            std,
            max: self.max,
            min: self.min,
            stat_max: self.mean + 3.0 * std,
            stat_min: self.mean - 3.0 * std,
            loss_percent: 100.0 * self.lost as f64 / self.n as f64,
            support_uplift_max: self.support_uplift_max,
            samples: self.n,
        }
    }

    /// The running state as a flat list (FMU state serialisation).
    pub fn state(&self) -> Vec<f64> {
        let mut s = self.filter.state().to_vec();
        s.extend([self.n as f64, self.mean, self.m2, self.max, self.min, self.lost as f64, self.support_uplift_max, self.filtered]);
        s.push(self.phase);
        s
    }

    pub fn set_state(&mut self, s: &[f64]) -> Result<(), String> {
        if s.len() != 14 {
            return Err(format!("statistics state has {} values, expected 14", s.len()));
        }
        self.filter.set_state(&s[..5]);
        self.n = s[5] as u64;
        self.mean = s[6];
        self.m2 = s[7];
        self.max = s[8];
        self.min = s[9];
        self.lost = s[10] as u64;
        self.support_uplift_max = s[11];
        self.filtered = s[12];
        self.phase = s[13];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Steady-state amplitude ratio of the filter at `f` [Hz].
    fn gain(f: f64, dt: f64) -> f64 {
        let mut flt = Butterworth4::new(20.0, dt).unwrap();
        let n = (4.0 / dt) as usize;
        let mut peak: f64 = 0.0;
        for i in 0..n {
            let y = flt.process((2.0 * PI * f * i as f64 * dt).sin());
            if i > n / 2 {
                peak = peak.max(y.abs());
            }
        }
        peak
    }

    #[test]
    fn butterworth_is_minus_3_db_at_20_hz() {
        let dt = 1e-4;
        assert!((gain(20.0, dt) - 0.5f64.sqrt()).abs() < 2e-3, "{}", gain(20.0, dt));
        // Flat pass band, 24 dB per octave beyond the cut-off: |H| = 1/√(1 + (f/fc)^8),
        // up to the bilinear transform's frequency warping (tiny at fs = 10 kHz).
        for f in [2.0, 10.0, 40.0, 80.0] {
            let exact = 1.0 / (1.0 + (f / 20.0f64).powi(8)).sqrt();
            assert!((gain(f, dt) / exact - 1.0).abs() < 0.02, "at {f} Hz: {} vs {exact}", gain(f, dt));
        }
    }

    #[test]
    fn sinusoid_statistics_are_the_closed_form() {
        // F = 120 + 30 sin(2π 3 t) over a whole number of periods: mean 120,
        // std 30/√2, max/min 120 ± 30 (the filter passes 3 Hz with gain 1 − 1e-7).
        let dt = 1e-3;
        let mut s = ContactStatistics::new(dt, (10.0, 20.0)).unwrap();
        for i in 0..=30_000 {
            let t = i as f64 * dt;
            s.push(t, 120.0 + 30.0 * (2.0 * PI * 3.0 * t).sin(), false);
        }
        let r = s.summary();
        assert!((r.mean - 120.0).abs() < 0.05, "{r:?}");
        assert!((r.std - 30.0 / 2f64.sqrt()).abs() < 0.05, "{r:?}");
        assert!((r.max - 150.0).abs() < 0.05 && (r.min - 90.0).abs() < 0.05, "{r:?}");
        assert!((r.stat_max - (r.mean + 3.0 * r.std)).abs() < 1e-12);
        assert!((r.stat_min - (r.mean - 3.0 * r.std)).abs() < 1e-12);
        assert_eq!(r.samples, 10_001);
        assert_eq!(r.loss_percent, 0.0);
    }

    #[test]
    fn only_the_section_counts_and_losses_are_a_percentage() {
        let mut s = ContactStatistics::new(1e-3, (1.0, 2.0)).unwrap();
        // Outside: a large force that must not count (filtered away by t = 1 s).
        for i in 0..1000 {
            s.push(i as f64 * 1e-3, 1000.0, false);
        }
        for i in 0..1000 {
            // 10 % of the samples lost.
            s.push(1.0 + i as f64 * 1e-3, 100.0, i % 10 == 0);
        }
        let r = s.summary();
        assert_eq!(r.samples, 1000);
        assert!((r.loss_percent - 10.0).abs() < 1e-12);
        // The filter started at 1000 N and falls to 100 N: the first samples in the
        // section still carry that history (the run-in is what absorbs it).
        assert!(r.max > 100.0);
        s.push_support_uplift(0.05);
        s.push_support_uplift(0.03);
        assert_eq!(s.summary().support_uplift_max, 0.05);
    }

    #[test]
    fn the_state_round_trips() {
        let mut a = ContactStatistics::new(1e-3, (0.0, 10.0)).unwrap();
        for i in 0..500 {
            a.push(i as f64 * 1e-3, (i as f64 * 0.1).sin(), i == 7);
        }
        let mut b = ContactStatistics::new(1e-3, (0.0, 10.0)).unwrap();
        b.set_state(&a.state()).unwrap();
        a.push(0.6, 3.0, false);
        b.push(0.6, 3.0, false);
        assert_eq!(a.summary(), b.summary());
        assert!(Butterworth4::new(20.0, 0.03).is_err());
    }

    /// Steps of `dt` give exactly what `push` gives; steps of dt/2, 1.5 dt and a
    /// mixture, with the force linear in between, give the same samples.
    #[test]
    fn steps_of_any_length_are_resampled_at_dt() {
        let dt = 2e-3;
        let force = |t: f64| 120.0 + 30.0 * (2.0 * PI * 3.0 * t).sin() + 20.0 * (2.0 * PI * 7.0 * t).cos();
        // (The section's ends lie between samples: rounding in the sum of the steps
        // cannot move a sample across them.)
        let run = |steps: &dyn Fn(usize) -> f64| {
            let mut s = ContactStatistics::new(dt, (0.5005, 1.5005)).unwrap();
            let (mut t, mut k) = (0.0, 0);
            while t < 2.0 {
                let h = steps(k);
                s.push_step(h, (t, force(t)), (t + h, force(t + h)), |f| f <= 0.0);
                t += h;
                k += 1;
            }
            s.summary()
        };
        let mut plain = ContactStatistics::new(dt, (0.5005, 1.5005)).unwrap();
        let mut t = 0.0;
        while t < 2.0 {
            t += dt;
            plain.push(t, force(t), false);
        }
        assert_eq!(run(&|_| dt), plain.summary());
        let reference = plain.summary();
        for (label, steps) in
            [("dt/2", &(|_| dt / 2.0) as &dyn Fn(usize) -> f64), ("1.5 dt", &|_| 1.5 * dt), ("mixed", &|k| [0.5, 1.5, 1.0, 0.25, 0.75, 3.0][k % 6] * dt)]
        {
            let r = run(steps);
            // Linear interpolation between step ends at most 6 ms apart errs by at most
            // h²/8 · max|F''| = (6 ms)²/8 · (30 (6π)² + 20 (14π)²) N/s² = 0.22 N.
            for (a, b) in [(r.mean, reference.mean), (r.std, reference.std), (r.max, reference.max), (r.min, reference.min)] {
                assert!((a - b).abs() < 0.22, "{label}: {r:?} vs {reference:?}");
            }
            assert_eq!(r.samples, reference.samples, "{label}");
        }
    }
}
