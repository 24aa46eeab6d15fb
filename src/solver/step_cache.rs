//! What a fixed-step integrator derives from its step size (a factorised effective
//! matrix), kept for the few step sizes met most recently: a co-simulation master
//! that alternates communication steps (1 ms and 3 ms, or the last short step before
//! an output point) then does not refactorise on every change.

/// The entries of the last `capacity` step sizes, least recently used first, the
/// current one last; keyed by the step's bits (equal step sizes are bitwise equal:
/// the caller rounds them, see `models::pantograph_catenary`). Never empty.
#[derive(Clone, Debug)]
pub struct StepCache<T> {
    entries: Vec<(u64, T)>,
    capacity: usize,
}

impl<T> StepCache<T> {
    /// A cache of `capacity` (at least 1) entries, holding `value` for step `h`.
    pub fn new(capacity: usize, h: f64, value: T) -> StepCache<T> {
        assert!(capacity >= 1, "a step cache holds at least the current entry");
        let mut entries = Vec::with_capacity(capacity);
        entries.push((h.to_bits(), value));
        StepCache { entries, capacity }
    }

    /// Makes the entry of step `h` the current one, if there is one.
    pub fn select(&mut self, h: f64) -> bool {
        let key = h.to_bits();
        match self.entries.iter().position(|(k, _)| *k == key) {
            Some(i) => {
                let e = self.entries.remove(i);
                self.entries.push(e);
                true
            }
            None => false,
        }
    }

    /// Adds `value` for step `h` as the current entry, dropping the least recently
    /// used one when full (or the old entry of the same step).
    pub fn insert(&mut self, h: f64, value: T) {
        let key = h.to_bits();
        self.entries.retain(|(k, _)| *k != key);
        if self.entries.len() >= self.capacity {
            self.entries.remove(0);
        }
        self.entries.push((key, value));
    }

    /// The step of the current entry [s].
    pub fn step(&self) -> f64 {
        f64::from_bits(self.entries[self.entries.len() - 1].0)
    }

    pub fn current(&self) -> &T {
        &self.entries[self.entries.len() - 1].1
    }

    pub fn current_mut(&mut self) -> &mut T {
        let n = self.entries.len();
        &mut self.entries[n - 1].1
    }

    /// Number of step sizes held.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Never: a cache holds its current entry from construction on.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Whether step `h` has an entry.
    pub fn contains(&self, h: f64) -> bool {
        self.entries.iter().any(|(k, _)| *k == h.to_bits())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alternating_steps_hit_and_the_least_recent_goes() {
        let mut c = StepCache::new(3, 2e-3, "2 ms");
        // Alternating two sizes: the second is made once, then found every time.
        assert!(!c.select(1e-3));
        c.insert(1e-3, "1 ms");
        for _ in 0..5 {
            assert!(c.select(2e-3) && *c.current() == "2 ms" && c.step() == 2e-3);
            assert!(c.select(1e-3) && *c.current() == "1 ms");
        }
        c.insert(1.5e-3, "1.5 ms");
        assert_eq!(c.len(), 3);
        // 2 ms is now the least recently used: a fourth size evicts it, not 1 ms.
        assert!(c.select(1e-3));
        c.insert(5e-4, "0.5 ms");
        assert_eq!(c.len(), 3);
        assert!(!c.contains(2e-3) && c.contains(1e-3) && c.contains(1.5e-3));
        // Keys are bits: a step one ulp off is another step.
        assert!(!c.contains(f64::from_bits(1e-3f64.to_bits() + 1)));
        // Re-inserting a held step replaces it instead of holding it twice.
        c.insert(1e-3, "1 ms again");
        assert_eq!((c.len(), *c.current()), (3, "1 ms again"));
        *c.current_mut() = "changed";
        assert!(c.select(1.5e-3) && c.select(1e-3) && *c.current() == "changed");
    }
}
