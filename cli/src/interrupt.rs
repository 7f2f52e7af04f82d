//! Ctrl-C during a long run: the first SIGINT asks the run to stop after the row it is writing,
//! so that the output ends on a whole row and the command says where it stopped; a second one
//! ends the process at once (exit status 130), as a user pressing it twice expects.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The start of the error message of an interrupted command; `main` exits with status 130
/// (128 + SIGINT, the shell's convention) on it.
pub const INTERRUPTED: &str = "interrupted by Ctrl-C";

/// Whether Ctrl-C was pressed since [`Interrupt::install`].
pub struct Interrupt(Arc<AtomicBool>);

impl Interrupt {
    /// Installs the handlers. Where they cannot be installed, Ctrl-C keeps its default action
    /// (the process ends at once) and [`Interrupt::requested`] stays false.
    pub fn install() -> Self {
        let flag = Arc::new(AtomicBool::new(false));
        #[cfg(unix)]
        {
            use signal_hook::consts::SIGINT;
            // The order matters: the exit handler runs first and sees the flag the first press
            // set, so only a second press exits.
            let _ =
                signal_hook::flag::register_conditional_shutdown(SIGINT, 130, Arc::clone(&flag))
                    .and_then(|_| signal_hook::flag::register(SIGINT, Arc::clone(&flag)));
        }
        Self(flag)
    }

    /// True once Ctrl-C has been pressed.
    pub fn requested(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}
