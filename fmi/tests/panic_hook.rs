//! A panic inside an FMI call reaches the host through the FMI logger only: the
//! panic hook stays silent for it, and hands every other panic to the hook it
//! replaced (its own test binary, since the hook is process-wide).

use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

static SEEN: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static MINE: Cell<bool> = const { Cell::new(false) };
}

#[test]
fn panics_inside_fmi_calls_are_silent_and_others_are_not() {
    // The host's hook: counts the panics of this thread.
    std::panic::set_hook(Box::new(|_| {
        if MINE.with(|m| m.get()) {
            SEEN.fetch_add(1, Ordering::SeqCst);
        }
    }));
    MINE.with(|m| m.set(true));
    let inside = railfmu_fmi::ffi::guarded(|| panic!("inside an FMI call"));
    assert!(inside.is_err());
    assert_eq!(SEEN.load(Ordering::SeqCst), 0, "the panic inside the FMU reached the host's hook");
    assert_eq!(railfmu_fmi::ffi::guarded(|| 7).unwrap(), 7);
    let outside = std::panic::catch_unwind(|| panic!("the host's own panic"));
    assert!(outside.is_err());
    assert_eq!(SEEN.load(Ordering::SeqCst), 1, "a panic outside the FMU no longer reaches the host's hook");
}
