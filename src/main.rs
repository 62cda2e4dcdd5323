//! The `cellc` command: the command line lives here, in [`cli`], and calls the library's facade.

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
