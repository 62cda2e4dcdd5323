//! The one way commands write to the terminal: stdout through [`print`], stderr through
//! [`eprint`]. No command calls `print!` (denied by clippy in `cli`).
//!
//! In: text. Out: the text on stdout, flushed, or a [`CliError`]: a closed pipe
//! (`cellc … | head -1`) is [`CliError::ClosedPipe`], which ends the command quietly with exit
//! 0, as ripgrep and cargo do; any other write error (a full disk) is a message and exit 1.
//! Stderr is best effort: when it cannot be written there is nowhere left to say so.

use std::io::{ErrorKind, Write};

use super::CliError;

/// Writes `text` to stdout and flushes it.
pub fn print(text: &str) -> Result<(), CliError> {
    let _whole = super::signal::Writing::start();
    write_to(&mut std::io::stdout().lock(), text)
}

/// [`print`] followed by a newline.
pub fn println(text: &str) -> Result<(), CliError> {
    let _whole = super::signal::Writing::start();
    let mut out = std::io::stdout().lock();
    write_to(&mut out, text)?;
    write_to(&mut out, "\n")
}

/// Writes `text` to `w` and flushes it; a closed pipe is [`CliError::ClosedPipe`], any other
/// error a message naming stdout.
pub fn write_to(w: &mut impl Write, text: &str) -> Result<(), CliError> {
    w.write_all(text.as_bytes())
        .and_then(|()| w.flush())
        .map_err(|e| match e.kind() {
            ErrorKind::BrokenPipe => CliError::ClosedPipe,
            _ => CliError::message(format!("cannot write to stdout: {e}")),
        })
}

/// Ends the command for clap's `e`: `--help` and `--version` through [`print`] (a closed pipe
/// exit 0, a full disk exit 1 with a message: clap's own `exit` ignores both), in colour on a
/// terminal unless `NO_COLOR` is set; a bad command line on stderr, exit 2.
pub fn clap_exit(e: &clap::Error) -> std::process::ExitCode {
    use std::io::IsTerminal;
    use std::process::ExitCode;
    if e.use_stderr() {
        let _ = e.print();
        return ExitCode::from(super::exit::USAGE);
    }
    let styled = e.render();
    let colour = std::io::stdout().is_terminal() && std::env::var_os("NO_COLOR").is_none();
    let text = if colour {
        styled.ansi().to_string()
    } else {
        styled.to_string()
    };
    match print(&text) {
        Ok(()) | Err(CliError::ClosedPipe) => ExitCode::SUCCESS,
        Err(err) => {
            eprint(&err.to_string());
            ExitCode::from(super::exit::FAILURE)
        }
    }
}

/// Writes `text` to stderr, ignoring failure; control characters other than line feeds and
/// tabs (which a terminal obeys: `cellc check $'\e[2J.cell'`) shown as U+FFFD.
pub fn eprint(text: &str) {
    let mut err = std::io::stderr().lock();
    let _ = err
        .write_all(terminal_safe(text).as_bytes())
        .and_then(|()| err.flush());
}

/// `text` with every control character but `\n` and `\t` replaced by U+FFFD.
pub fn terminal_safe(text: &str) -> String {
    text.chars()
        .map(|c| {
            if c.is_control() && c != '\n' && c != '\t' {
                '\u{fffd}'
            } else {
                c
            }
        })
        .collect()
}

/// [`eprint`] followed by a newline.
pub fn eprintln(text: &str) {
    eprint(&format!("{text}\n"));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A writer failing with one error kind.
    struct Failing(ErrorKind);

    impl Write for Failing {
        fn write(&mut self, _: &[u8]) -> std::io::Result<usize> {
            Err(std::io::Error::from(self.0))
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn a_closed_pipe_is_quiet_and_other_errors_exit_1() {
        let pipe = write_to(&mut Failing(ErrorKind::BrokenPipe), "x").unwrap_err();
        assert!(matches!(pipe, CliError::ClosedPipe));
        assert_eq!(pipe.exit_code(), 0);
        assert_eq!(pipe.to_string(), "");
        let full = write_to(&mut Failing(ErrorKind::StorageFull), "x").unwrap_err();
        assert_eq!(full.exit_code(), 1);
        assert!(
            full.to_string().contains("cannot write to stdout"),
            "{full}"
        );
    }
}
