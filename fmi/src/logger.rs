//! Logging through the host's `fmi2CallbackLogger`, filtered by the categories
//! enabled with `fmi2SetDebugLogging`. Warnings, errors and fatal messages are always logged.

use crate::types::{CallbackLogger, Fmi2ComponentEnvironment, Status};
use crate::xml::LOG_CATEGORIES;
use std::ffi::CString;

pub struct Logger {
    callback: Option<CallbackLogger>,
    environment: Fmi2ComponentEnvironment,
    instance_name: CString,
    logging_on: bool,
    /// Enabled categories, in the order of [`LOG_CATEGORIES`].
    enabled: [bool; LOG_CATEGORIES.len()],
}

// The environment pointer is the host's and only handed back to it.
unsafe impl Send for Logger {}

impl Logger {
    pub fn new(callback: Option<CallbackLogger>, environment: Fmi2ComponentEnvironment, instance_name: &str, logging_on: bool) -> Self {
        Logger {
            callback,
            environment,
            instance_name: to_cstring(instance_name),
            logging_on,
            // loggingOn enables every category but the per-call trace, which must be
            // asked for by name (or by enabling all categories).
            enabled: std::array::from_fn(|i| logging_on && LOG_CATEGORIES[i].0 != "logAll"),
        }
    }

    /// `fmi2SetDebugLogging`: with no category named, all are switched; otherwise only
    /// the named ones, and debug logging stays on while any category is enabled.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        // Warnings and errors stay on regardless of these switches (see `status`).
        if categories.is_empty() {
            self.enabled = [on; LOG_CATEGORIES.len()];
        } else {
            let mut enabled = self.enabled;
            for c in categories {
                let i = LOG_CATEGORIES.iter().position(|(n, _)| n == c).ok_or_else(|| format!("unknown log category '{c}'"))?;
                enabled[i] = on;
            }
            self.enabled = enabled;
        }
        self.logging_on = self.enabled.iter().any(|&e| e);
        Ok(())
    }

    fn category_enabled(&self, name: &str) -> bool {
        let on = |n: &str| LOG_CATEGORIES.iter().position(|(c, _)| *c == n).map(|i| self.enabled[i]).unwrap_or(false);
        self.logging_on && (on(name) || on("logAll"))
    }

    /// Whether per-call tracing is on.
    fn tracing(&self) -> bool {
        self.logging_on && self.enabled[LOG_CATEGORIES.len() - 1]
    }

    /// Logs a message with the category that matches its status.
    pub fn status(&self, status: Status, message: &str) {
        let category = match status {
            Status::Ok | Status::Pending => "logAll",
            Status::Warning => "logStatusWarning",
            Status::Discard => "logStatusDiscard",
            Status::Error => "logStatusError",
            Status::Fatal => "logStatusFatal",
        };
        // A warning, an error or a fatal message says why a call did not return
        // fmi2OK: the status alone would tell the user nothing. (A discard's reason
        // is repeated by the calls that its state refuses.)
        let always = matches!(status, Status::Warning | Status::Error | Status::Fatal);
        if always || self.category_enabled(category) {
            self.emit(status, category, message);
        }
    }

    /// An event (initialization, restore, termination): category `logEvents`.
    pub fn event(&self, message: &str) {
        if self.category_enabled("logEvents") {
            self.emit(Status::Ok, "logEvents", message);
        }
    }

    /// A trace of an FMI call: category `logAll` only.
    pub fn trace(&self, message: impl FnOnce() -> String) {
        if self.tracing() {
            self.emit(Status::Ok, "logAll", &message());
        }
    }

    fn emit(&self, status: Status, category: &str, message: &str) {
        if let Some(cb) = self.callback {
            let category = to_cstring(category);
            let message = to_cstring(message);
            // SAFETY: the host gave this logger; the format is the constant "%s" and
            // the single variadic argument a NUL-terminated string, so no `%` in the
            // message is interpreted.
            unsafe {
                cb(self.environment, self.instance_name.as_ptr(), status as i32, category.as_ptr(), c"%s".as_ptr(), message.as_ptr());
            }
        }
    }
}

fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{FFFD}")).expect("NULs were replaced")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn categories_switch_individually() {
        let mut off = Logger::new(None, std::ptr::null_mut(), "x", false);
        off.set_debug_logging(true, &["logStatusDiscard".into()]).unwrap();
        assert!(off.category_enabled("logStatusDiscard") && !off.category_enabled("logEvents"));
        let mut l = Logger::new(None, std::ptr::null_mut(), "x", true);
        assert!(l.category_enabled("logEvents") && !l.tracing());
        l.set_debug_logging(false, &["logAll".into()]).unwrap();
        assert!(l.category_enabled("logEvents"), "switching logAll off must leave the others on");
        l.set_debug_logging(false, &[]).unwrap();
        assert!(!l.category_enabled("logEvents") && !l.category_enabled("logStatusWarning"));
        l.set_debug_logging(true, &["logStatusWarning".into()]).unwrap();
        assert!(l.category_enabled("logStatusWarning") && !l.category_enabled("logEvents"));
        assert!(l.set_debug_logging(true, &["nonsense".into()]).is_err());
        l.set_debug_logging(true, &[]).unwrap();
        assert!(l.tracing());
    }
}
