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
    /// Set when the command saw the first signal at a step boundary ([`Interrupt::received`]):
    /// from then on it ends by itself, and the watchdog of [`watch_the_first_signal`] stands down.
    seen: Arc<AtomicBool>,
}

/// The environment variable that sets the watchdog's grace, in seconds (default
/// [`DEFAULT_GRACE_S`]).
pub(super) const GRACE_VAR: &str = "BUBBLE_COSIM_SIGNAL_GRACE";

/// How long after the first signal a command may take to reach its next step boundary before
/// it is ended at once: a fluid step takes milliseconds to a few seconds, but a step can stall
/// (an integrator whose steps shrink without end), and then a signal that only asks for the
/// next boundary would never be honoured.
pub(super) const DEFAULT_GRACE_S: f64 = 10.0;

fn grace() -> std::time::Duration {
    let s = std::env::var(GRACE_VAR)
        .ok()
        .and_then(|v| v.parse::<f64>().ok())
        .filter(|s| s.is_finite() && *s >= 0.0)
        .unwrap_or(DEFAULT_GRACE_S);
    std::time::Duration::from_secs_f64(s)
}

/// After the first signal: if the command has not seen it at a step boundary within the grace,
/// end it at once (as a second signal does), saying why.
fn watch_the_first_signal(sig: i32, seen: &Arc<AtomicBool>) {
    let seen = Arc::clone(seen);
    let grace = grace();
    std::thread::spawn(move || {
        std::thread::sleep(grace);
        if !seen.load(Ordering::SeqCst) {
            eprintln!(
                "bubble-cosim: {}: the step in progress did not end within {:.0} s of the signal \
                 (a stalled step?): ended at once, without writing its results",
                signal_name(sig),
                grace.as_secs_f64()
            );
            end_now(128 + sig);
        }
    });
}

impl Interrupt {
    pub(super) fn install(second: Second) -> std::io::Result<Interrupt> {
        let signal = Arc::new(AtomicUsize::new(0));
        let hard = Arc::new(AtomicBool::new(false));
        let seen = Arc::new(AtomicBool::new(false));
        let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])?;
        let (s, h, w) = (Arc::clone(&signal), Arc::clone(&hard), Arc::clone(&seen));
        std::thread::spawn(move || {
            for sig in signals.forever() {
                if s.compare_exchange(0, sig as usize, Ordering::SeqCst, Ordering::SeqCst)
                    .is_ok()
                {
                    watch_the_first_signal(sig, &w);
                    continue;
                }
                h.store(true, Ordering::SeqCst);
                if second == Second::Exit {
                    end_now(128 + sig);
                }
            }
        });
        let it = Interrupt { signal, hard, seen };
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
        let seen = Arc::clone(&self.seen);
        std::thread::spawn(move || {
            use std::io::Read;
            let mut stdin = std::io::stdin();
            let mut b = [0u8; 1];
            loop {
                match stdin.read(&mut b) {
                    Ok(1) if b[0] == b'T' => {
                        if s.compare_exchange(
                            0,
                            SIGTERM as usize,
                            Ordering::SeqCst,
                            Ordering::SeqCst,
                        )
                        .is_ok()
                        {
                            watch_the_first_signal(SIGTERM, &seen);
                        }
                    }
                    Ok(1) => {}
                    Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                    // end of file (or no pipe): the sweep that started this case is gone
                    _ => end_now(1),
                }
            }
        });
    }

    /// The signal received, if any. Asked at a step boundary: once it answers a signal, the
    /// command is ending by itself and the watchdog stands down.
    pub(super) fn received(&self) -> Option<i32> {
        match self.signal.load(Ordering::SeqCst) {
            0 => None,
            s => {
                self.seen.store(true, Ordering::SeqCst);
                Some(s as i32)
            }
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
