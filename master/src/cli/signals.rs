//! SIGINT and SIGTERM for the long commands (run, sweep).

/// SIGINT and SIGTERM: the first one asks the run to stop at the next step boundary (and write
/// everything up to there), a second one ends the process at once.
pub(super) struct Interrupt {
    signal: std::sync::Arc<std::sync::atomic::AtomicUsize>,
}

impl Interrupt {
    pub(super) fn install() -> std::io::Result<Interrupt> {
        use signal_hook::consts::{SIGINT, SIGTERM};
        use std::sync::atomic::AtomicBool;
        use std::sync::Arc;
        let signal = Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let again = Arc::new(AtomicBool::new(false));
        for sig in [SIGINT, SIGTERM] {
            // Registered first, so it sees the flag of an earlier signal only.
            signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(&again))?;
            signal_hook::flag::register(sig, Arc::clone(&again))?;
            signal_hook::flag::register_usize(sig, Arc::clone(&signal), sig as usize)?;
        }
        Ok(Interrupt { signal })
    }

    /// The signal received, if any.
    pub(super) fn received(&self) -> Option<i32> {
        match self.signal.load(std::sync::atomic::Ordering::Relaxed) {
            0 => None,
            s => Some(s as i32),
        }
    }
}

pub(super) fn signal_name(sig: i32) -> String {
    match sig {
        signal_hook::consts::SIGINT => "SIGINT".into(),
        signal_hook::consts::SIGTERM => "SIGTERM".into(),
        s => format!("signal {s}"),
    }
}
