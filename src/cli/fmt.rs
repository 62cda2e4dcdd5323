//! `cellc fmt FILE [--check]`: print a file in canonical layout, or check that it already is.
//!
//! In: one path. Out: the formatted text on stdout (or nothing with `--check`); exit 1 when the
//! file does not parse or, with `--check`, would change.

use super::out;
use super::{CliError, CmdResult};
use cellc::SourceMap;

/// Arguments of `cellc fmt`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: std::path::PathBuf,
    /// Print nothing; exit 1 if the file is not in canonical layout.
    #[arg(long)]
    pub check: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    let written = args.file.to_string_lossy().into_owned();
    let bytes = cellc::read_input(&args.file)
        .map_err(|e| CliError::message(format!("cannot read `{written}`: {e}")))?;
    let (text, bad) = cellc::decode(&bytes);
    let mut sources = SourceMap::default();
    let id = sources.add(written.clone(), args.file.clone(), cellc::printable(&text));
    if let Some(offset) = bad {
        return Err(CliError::diagnostics(
            &sources,
            &[cellc::not_utf8(id, offset)],
        ));
    }
    let formatted =
        cellc::format_cell(&text, id).map_err(|d| CliError::diagnostics(&sources, &[*d]))?;
    if args.check {
        if formatted != text {
            return Err(CliError::message(format!(
                "`{written}` is not formatted; run `cellc fmt {written}`"
            )));
        }
        return Ok(());
    }
    out::print(&formatted)
}
