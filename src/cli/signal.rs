//! SIGINT and SIGTERM: outside a solve they end cellc at once (exit 130 or 143, nothing is
//! lost that was not yet computed); during a solve the first one stops HiGHS through its
//! callback ([`cellc::Interrupt`]), the command writes the best schedule found with its
//! gap and exits with the same code; a second one ends cellc at once.
//!
//! Built on signal-hook (its handlers only store to atomics, which is async-signal-safe).

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

use cellc::Interrupt;

/// The handlers' shared state.
struct State {
    /// Set by the first signal.
    interrupt: Interrupt,
    /// True outside [`Solving`]: a signal then ends the process at once.
    idle: Arc<AtomicBool>,
    /// The number of the signal received (0: none).
    signal: Arc<AtomicUsize>,
}

static STATE: OnceLock<State> = OnceLock::new();

fn state() -> &'static State {
    STATE.get_or_init(|| State {
        interrupt: Interrupt::default(),
        idle: Arc::new(AtomicBool::new(true)),
        signal: Arc::new(AtomicUsize::new(0)),
    })
}

/// Installs the handlers (once, from `main`). Failing to install them leaves the default
/// action (terminate), which loses nothing already written.
pub fn install() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    use signal_hook::flag;
    let s = state();
    for sig in [SIGINT, SIGTERM] {
        let code = i32::from(super::exit::interrupted(sig));
        // Run in this order: a second signal, or one outside a solve, exits at once.
        let _ = flag::register_conditional_shutdown(sig, code, Arc::clone(s.interrupt.flag()));
        let _ = flag::register_conditional_shutdown(sig, code, Arc::clone(&s.idle));
        let _ = flag::register_usize(sig, Arc::clone(&s.signal), sig as usize);
        let _ = flag::register(sig, Arc::clone(s.interrupt.flag()));
    }
}

/// The interrupt the solver options carry.
pub fn interrupt() -> Interrupt {
    state().interrupt.clone()
}

/// The signal that interrupted the solve, if one did.
pub fn received() -> Option<i32> {
    match state().signal.load(Ordering::SeqCst) {
        0 => None,
        n => i32::try_from(n).ok(),
    }
}

/// While alive, a signal stops the solver instead of the process: hold it from the first
/// solve until the results are written.
pub struct Solving(());

impl Solving {
    /// Enters the solving phase.
    pub fn start() -> Self {
        state().idle.store(false, Ordering::SeqCst);
        Solving(())
    }
}

impl Drop for Solving {
    fn drop(&mut self) {
        state().idle.store(true, Ordering::SeqCst);
    }
}

/// While alive, a signal waits instead of ending the process at once (outside a solve: inside
/// one, [`Solving`] holds it already): held while a document is written to stdout, so that it
/// is written whole. Outside a solve, the process then ends with the signal's code as the
/// guard drops; inside one, the command ends as [`Solving`] says.
pub struct Writing(bool);

impl Writing {
    /// Holds signals until dropped.
    pub fn start() -> Self {
        Writing(state().idle.swap(false, Ordering::SeqCst))
    }
}

impl Drop for Writing {
    fn drop(&mut self) {
        if self.0 {
            state().idle.store(true, Ordering::SeqCst);
            // Outside a solve a signal ends cellc at once: now that the document is whole.
            if let Some(sig) = received() {
                super::out::eprint(&super::CliError::Interrupted(sig, true).to_string());
                std::process::exit(i32::from(super::exit::interrupted(sig)));
            }
        }
    }
}

/// The signal's name for messages.
pub fn name(signal: i32) -> &'static str {
    match signal {
        signal_hook::consts::SIGINT => "SIGINT",
        signal_hook::consts::SIGTERM => "SIGTERM",
        _ => "a signal",
    }
}
