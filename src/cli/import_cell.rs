//! `cellc import FILE.xml [--instance N] [-o DIR]`: the instances of a dataset of the public
//! benchmark (`dataset.xsd`) as readable cyclic `.cell` files.
//!
//! Each instance is written by [`cellc::to_cell`] and lowered back before it is
//! written: a text that would not lower to the instance it came from (field by field,
//! [`cellc::differences`]) is an error, never a file. With `-o DIR` every
//! selected instance is a file `STEM-N.cell` in DIR, written whole (a staging directory renamed
//! into place, with `cellc-manifest.json`); without it the one selected instance (`--instance
//! N`, needed when the dataset has several) is printed on stdout.

use std::path::{Path, PathBuf};

use super::import::{load_dataset, selected};
use super::outdir::OutDir;
use super::{CliError, CmdResult, out};
use cellc::{AnyCell, load_any_str};
use cellc::{Origin, as_written, differences, to_cell};

/// Arguments of `cellc import`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The dataset (`.xml`, format dataset.xsd).
    pub file: PathBuf,
    /// Write only instance N (from 0); without `-o`, needed when the dataset has several.
    #[arg(long, value_name = "N")]
    pub instance: Option<usize>,
    /// Write one `.cell` file per instance into DIR (default: instance N on stdout).
    #[arg(long, short = 'o', value_name = "DIR")]
    pub out: Option<PathBuf>,
}

/// The file name of instance `k` of the dataset at `path`.
pub fn file_name(path: &Path, k: usize) -> String {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "dataset".to_string());
    format!("{stem}-{k}.cell")
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    if !super::import::is_xml(&args.file) {
        return Err(CliError::Usage(format!(
            "{}: `cellc import` reads a dataset (.xml, format dataset.xsd)",
            args.file.display()
        )));
    }
    let mut dir = args.out.as_deref().map(OutDir::prepare).transpose()?;
    let data = load_dataset(&args.file)?;
    let picked = selected(&data, args.instance)?;
    if dir.is_none() && picked.len() > 1 {
        return Err(CliError::Usage(format!(
            "{} has {} instances: choose one with --instance N, or write them all with -o DIR",
            args.file.display(),
            picked.len()
        )));
    }
    let mut texts = Vec::new();
    for &k in &picked {
        let name = file_name(&args.file, k);
        texts.push((name, cell_text(&data, &args.file, k)?));
    }
    match dir.take() {
        Some(mut d) => {
            for (name, text) in &texts {
                d.write(name, text.as_bytes())?;
            }
            d.commit("import", &args.file, "complete")?;
            let dir = args.out.as_deref().unwrap_or(Path::new("."));
            let list: Vec<String> = texts
                .iter()
                .map(|(n, _)| dir.join(n).display().to_string())
                .collect();
            out::print(&format!("wrote {}\n", list.join(", ")))
        }
        None => out::print(texts.first().map_or("", |t| t.1.as_str())),
    }
}

/// The `.cell` text of instance `k`, checked to lower back to it.
fn cell_text(data: &cellc::Dataset, file: &Path, k: usize) -> Result<String, CliError> {
    let cell = &data.instances[k];
    let origin = Origin {
        file: file.display().to_string(),
        index: k,
        dataset: [data.name.clone(), data.desc.clone()]
            .into_iter()
            .flatten()
            .collect(),
        operations: data.operations.get(k).cloned().unwrap_or_default(),
    };
    let text =
        to_cell(cell, &origin).map_err(|e| CliError::message(format!("instance {k}: {e}")))?;
    let name = file_name(file, k);
    let back = match load_any_str(&name, &text) {
        Ok(AnyCell::Cyclic(c, _)) => c,
        Ok(AnyCell::Ordinary(..)) => {
            return Err(CliError::message(format!(
                "instance {k}: the written cell is not cyclic"
            )));
        }
        Err(f) => {
            return Err(CliError::message(format!(
                "instance {k}: the written cell does not lower:\n{}",
                f.render()
            )));
        }
    };
    let diff = differences(&as_written(cell), &back);
    if !diff.is_empty() {
        return Err(CliError::message(format!(
            "instance {k}: the written cell would not read back as the dataset's: {}",
            diff.join("; ")
        )));
    }
    Ok(text)
}
