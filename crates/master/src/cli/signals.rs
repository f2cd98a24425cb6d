//! SIGINT, SIGTERM and SIGHUP for the long commands (run, couple, sweep), and the control pipe of
//! a sweep's case.

use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// Set by a sweep for its case processes, and by `run --estimate-error` for its coarse levels
/// ([`master::sweep::CASE_ENV`]).
pub(super) const SWEEP_CASE_VAR: &str = master::sweep::CASE_ENV;

/// How long a sweep's case waits for its output folder: a case process of a sweep that was
/// killed ends at once when it sees its sweep gone, so the folder is free within moments.
pub(super) const SWEEP_CASE_WAIT: std::time::Duration = std::time::Duration::from_secs(30);

/// Whether this process is a sweep's case ([`SWEEP_CASE_VAR`]).
pub(super) fn is_sweep_case() -> bool {
    std::env::var_os(SWEEP_CASE_VAR).is_some()
}

/// How long a command waits for its output folder held by another process: not at all (it is
/// refused naming the other process), except in a sweep's case ([`SWEEP_CASE_WAIT`]).
pub(super) fn out_wait() -> std::time::Duration {
    if is_sweep_case() {
        SWEEP_CASE_WAIT
    } else {
        std::time::Duration::ZERO
    }
}

/// What the second signal does.
#[derive(Clone, Copy, PartialEq)]
pub(super) enum Second {
    /// End the process at once, after removing what it registered to be removed
    /// ([`master::cleanup`]): its staging folder, the FMUs' unpacked folders, its lock.
    Exit,
    /// Only set [`Interrupt::hard`]: the sweep kills its cases, clears their folders and ends.
    Flag,
}

/// SIGINT, SIGTERM, SIGHUP: the first one asks the command to stop at the next step (window,
/// case) boundary and write everything up to there; a second one ends it at once ([`Second`]).
pub(super) struct Interrupt {
    signal: Arc<AtomicUsize>,
    hard: Arc<AtomicBool>,
}

impl Interrupt {
    pub(super) fn install(second: Second) -> std::io::Result<Interrupt> {
        let signal = Arc::new(AtomicUsize::new(0));
        let hard = Arc::new(AtomicBool::new(false));
        let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])?;
        let (s, h) = (Arc::clone(&signal), Arc::clone(&hard));
        std::thread::spawn(move || {
            for sig in signals.forever() {
                if s.compare_exchange(0, sig as usize, Ordering::SeqCst, Ordering::SeqCst)
                    .is_ok()
                {
                    continue;
                }
                h.store(true, Ordering::SeqCst);
                if second == Second::Exit {
                    end_now(128 + sig);
                }
            }
        });
        let it = Interrupt { signal, hard };
        if is_sweep_case() {
            // the sweep's private temporary folder of this case (its FMUs are unpacked there),
            // recognised by its name (a TMPDIR of the user's is never removed)
            let tmp = std::env::temp_dir();
            if tmp.extension().is_some_and(|e| e == "tmpdir") {
                std::mem::forget(master::cleanup::register(tmp));
            }
            it.watch_sweep();
        }
        Ok(it)
    }

    /// A sweep's case: read the control pipe on stdin ([`SWEEP_CASE_VAR`]).
    fn watch_sweep(&self) {
        let s = Arc::clone(&self.signal);
        std::thread::spawn(move || {
            use std::io::Read;
            let mut stdin = std::io::stdin();
            let mut b = [0u8; 1];
            loop {
                match stdin.read(&mut b) {
                    Ok(1) if b[0] == b'T' => {
                        let _ = s.compare_exchange(
                            0,
                            SIGTERM as usize,
                            Ordering::SeqCst,
                            Ordering::SeqCst,
                        );
                    }
                    Ok(1) => {}
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                    // end of file (or no pipe): the sweep that started this case is gone
                    _ => end_now(1),
                }
            }
        });
    }

    /// The signal received, if any.
    pub(super) fn received(&self) -> Option<i32> {
        match self.signal.load(Ordering::SeqCst) {
            0 => None,
            s => Some(s as i32),
        }
    }

    /// A second signal arrived ([`Second::Flag`]).
    pub(super) fn hard(&self) -> bool {
        self.hard.load(Ordering::SeqCst)
    }
}

/// Remove what this process registered ([`master::cleanup`]) and exit with `status`, running no
/// destructor (another thread may be inside an FMU).
fn end_now(status: i32) -> ! {
    master::cleanup::remove_all();
    signal_hook::low_level::exit(status)
}

pub(super) fn signal_name(sig: i32) -> String {
    match sig {
        SIGINT => "SIGINT".into(),
        SIGTERM => "SIGTERM".into(),
        SIGHUP => "SIGHUP".into(),
        s => format!("signal {s}"),
    }
}
