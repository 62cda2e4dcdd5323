//! `--out DIR`: an output directory written whole. It is checked before any work: the
//! results are written into a fresh staging directory beside it (`.DIR.cellc-PID`), which
//! replaces DIR only once every file is in it, with a `cellc-manifest.json` naming the files
//! and the run. A failed or interrupted run leaves DIR as it was. A non-empty DIR without a
//! manifest is refused, so cellc never replaces a directory it did not write.
//!
//! A rerun replaces only what the previous run wrote (the files its manifest names). Every
//! other entry of DIR (the input file, the user's notes) is carried into the staging directory
//! first, as a hard link (a copy where a link cannot be made), so it survives the swap whole;
//! a file of this run that would overwrite one of them is refused. A DIR that is a symbolic
//! link to a directory stays a link: the directory it points to is the one replaced.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use super::CliError;

/// The manifest's file name.
pub const MANIFEST: &str = "cellc-manifest.json";

/// The manifest: which run wrote the directory and what it holds.
#[derive(Debug, serde::Serialize, serde::Deserialize, PartialEq)]
pub struct Manifest {
    /// `cellc` and its version.
    pub writer: String,
    /// The command (`solve`, `sweep`).
    pub command: String,
    /// The input file as given.
    pub input: String,
    /// How the run ended (`complete`, or `interrupted` with the best schedule found).
    pub status: String,
    /// The files written, sorted.
    pub files: Vec<String>,
}

/// An output directory being written: files go to its staging directory until
/// [`OutDir::commit`].
#[derive(Debug)]
pub struct OutDir {
    /// The directory given, or the one it links to.
    target: PathBuf,
    /// As the user wrote it, for messages.
    given: PathBuf,
    staging: PathBuf,
    files: Vec<String>,
    /// Entries of a previous run's DIR that cellc did not write (relative paths, files and
    /// links; directories are made as needed).
    foreign: BTreeSet<PathBuf>,
    committed: bool,
}

fn cannot(target: &Path, what: impl std::fmt::Display) -> CliError {
    CliError::message(format!("cannot use `--out {}`: {what}", target.display()))
}

/// `given`, or the directory it is a symbolic link to.
fn resolve(given: &Path) -> Result<PathBuf, CliError> {
    let is_link = std::fs::symlink_metadata(given).is_ok_and(|m| m.file_type().is_symlink());
    if !is_link {
        return Ok(given.to_path_buf());
    }
    match std::fs::canonicalize(given) {
        Ok(p) if p.is_dir() => Ok(p),
        Ok(_) => Err(cannot(
            given,
            "it is a link to something that is not a directory",
        )),
        Err(e) => Err(cannot(
            given,
            format!("it is a link that leads nowhere ({e})"),
        )),
    }
}

/// The entries of `dir` a previous run (its manifest) did not write: relative paths of files
/// and links. With a manifest that cannot be read, every entry but the manifest.
fn foreign_entries(dir: &Path) -> Result<BTreeSet<PathBuf>, std::io::Error> {
    let ours: BTreeSet<PathBuf> = std::fs::read(dir.join(MANIFEST))
        .ok()
        .and_then(|b| serde_json::from_slice::<Manifest>(&b).ok())
        .map(|m| m.files.iter().map(PathBuf::from).collect())
        .unwrap_or_default();
    let mut out = BTreeSet::new();
    let mut todo = vec![PathBuf::new()];
    while let Some(rel) = todo.pop() {
        for e in std::fs::read_dir(dir.join(&rel))? {
            let e = e?;
            let path = rel.join(e.file_name());
            if e.file_type()?.is_dir() {
                todo.push(path);
            } else if path != Path::new(MANIFEST) && !ours.contains(&path) {
                out.insert(path);
            }
        }
    }
    Ok(out)
}

/// Puts `from` at `to` without touching `from`: a hard link, a copy of the link, or a copy.
fn carry(from: &Path, to: &Path) -> std::io::Result<()> {
    if let Some(parent) = to.parent() {
        std::fs::create_dir_all(parent)?;
    }
    let meta = std::fs::symlink_metadata(from)?;
    if meta.file_type().is_symlink() {
        return std::os::unix::fs::symlink(std::fs::read_link(from)?, to);
    }
    if std::fs::hard_link(from, to).is_ok() {
        return Ok(());
    }
    std::fs::copy(from, to).map(|_| ())
}

impl OutDir {
    /// Checks `given` and creates the staging directory beside it (and its parents).
    pub fn prepare(given: &Path) -> Result<OutDir, CliError> {
        let target = resolve(given)?;
        let mut foreign = BTreeSet::new();
        if target.exists() {
            if !target.is_dir() {
                return Err(cannot(given, "it exists and is not a directory"));
            }
            let mut entries = std::fs::read_dir(&target).map_err(|e| cannot(given, e))?;
            if entries.next().is_some() && !target.join(MANIFEST).is_file() {
                return Err(cannot(
                    given,
                    format!(
                        "it is not empty and holds no {MANIFEST}, so cellc did not write it; \
                         choose a new or empty directory"
                    ),
                ));
            }
            foreign = foreign_entries(&target).map_err(|e| cannot(given, e))?;
        }
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .filter(|n| n != "." && n != "..")
            .ok_or_else(|| cannot(given, "it has no directory name"))?;
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| cannot(given, e))?;
        let staging = parent.join(format!(".{name}.cellc-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&staging);
        std::fs::create_dir(&staging).map_err(|e| cannot(given, e))?;
        Ok(OutDir {
            target,
            given: given.to_path_buf(),
            staging,
            files: Vec::new(),
            foreign,
            committed: false,
        })
    }

    /// Writes one file `name` into the directory. A name that a file cellc did not write
    /// already holds is refused.
    pub fn write(&mut self, name: &str, bytes: &[u8]) -> Result<(), CliError> {
        let shown = self.given.join(name);
        if self.foreign.contains(Path::new(name)) {
            return Err(CliError::message(format!(
                "cannot write {}: a file cellc did not write is there; move it or choose \
                 another --out",
                shown.display()
            )));
        }
        let path = self.staging.join(name);
        write_synced(&path, bytes)
            .map_err(|e| CliError::message(format!("cannot write {}: {e}", shown.display())))?;
        self.files.push(name.to_string());
        Ok(())
    }

    /// Writes the manifest and puts the directory in place of the target: the entries a
    /// previous run did not write are carried over, the rest of the old directory removed.
    pub fn commit(mut self, command: &str, input: &Path, status: &str) -> Result<(), CliError> {
        let mut files = self.files.clone();
        files.sort();
        let manifest = Manifest {
            writer: format!("cellc {}", env!("CARGO_PKG_VERSION")),
            command: command.to_string(),
            input: input.display().to_string(),
            status: status.to_string(),
            files,
        };
        let text = serde_json::to_string_pretty(&manifest)
            .map_err(|e| CliError::message(format!("manifest: {e}")))?;
        self.write(MANIFEST, format!("{text}\n").as_bytes())?;
        let given = self.given.clone();
        let fail = |e: std::io::Error| {
            CliError::message(format!(
                "cannot move the results into {}: {e}",
                given.display()
            ))
        };
        for rel in &self.foreign {
            carry(&self.target.join(rel), &self.staging.join(rel)).map_err(|e| {
                CliError::message(format!(
                    "cannot keep {} (cellc did not write it) in the new results: {e}",
                    given.join(rel).display()
                ))
            })?;
        }
        // An empty or absent target is replaced in one rename; a previous run's is moved
        // aside first, then removed (the carried entries live on as their links).
        let target = &self.target;
        if std::fs::rename(&self.staging, target).is_err() {
            let old = self.staging.with_extension("old");
            std::fs::rename(target, &old).map_err(fail)?;
            if let Err(e) = std::fs::rename(&self.staging, target) {
                let _ = std::fs::rename(&old, target);
                return Err(fail(e));
            }
            let _ = std::fs::remove_dir_all(&old);
        }
        self.committed = true;
        Ok(())
    }
}

impl Drop for OutDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

/// Checks before any work that a file can be written at `path` (`-o`, `--plot`): not a
/// directory, in an existing directory that takes a new file.
pub fn check_file(path: &Path) -> Result<(), CliError> {
    let bad =
        |what: String| CliError::message(format!("cannot write `{}`: {what}", path.display()));
    if path.is_dir() {
        return Err(bad("it is a directory".into()));
    }
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if !parent.is_dir() {
        return Err(bad(format!("no directory `{}`", parent.display())));
    }
    let probe = parent.join(format!(".cellc-probe-{}", std::process::id()));
    std::fs::File::create(&probe).map_err(|e| bad(e.to_string()))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    use std::io::Write as _;
    let mut f = std::fs::File::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("cellc-outdir-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        d
    }

    #[test]
    fn a_directory_is_replaced_whole_and_a_failed_run_leaves_it_as_it_was() {
        let d = tmp("whole");
        let mut a = OutDir::prepare(&d).unwrap();
        a.write("one.txt", b"1").unwrap();
        a.write("two.txt", b"2").unwrap();
        a.commit("solve", Path::new("x.cell"), "complete").unwrap();
        // A second run that writes only one file and then fails: nothing changes.
        let mut b = OutDir::prepare(&d).unwrap();
        b.write("one.txt", b"changed").unwrap();
        drop(b);
        assert_eq!(std::fs::read(d.join("one.txt")).unwrap(), b"1");
        // A third run that completes with one file: the other one of the first run is gone.
        let mut c = OutDir::prepare(&d).unwrap();
        c.write("one.txt", b"3").unwrap();
        c.commit("solve", Path::new("x.cell"), "complete").unwrap();
        let mut names: Vec<String> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        assert_eq!(names, ["cellc-manifest.json", "one.txt"]);
        let m: Manifest =
            serde_json::from_slice(&std::fs::read(d.join(MANIFEST)).unwrap()).unwrap();
        assert_eq!(m.files, ["one.txt"]);
        // No staging directory is left beside it.
        let parent = d.parent().unwrap();
        let stray = std::fs::read_dir(parent).unwrap().any(|e| {
            let n = e.unwrap().file_name().to_string_lossy().into_owned();
            n.starts_with(&format!(
                ".{}.cellc-",
                d.file_name().unwrap().to_string_lossy()
            ))
        });
        assert!(!stray);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_foreign_directory_or_a_file_is_refused_before_any_work() {
        let d = tmp("foreign");
        std::fs::create_dir_all(&d).unwrap();
        std::fs::write(d.join("mine.txt"), b"user data").unwrap();
        let e = OutDir::prepare(&d).unwrap_err();
        assert!(
            e.to_string().contains("holds no cellc-manifest.json"),
            "{e}"
        );
        assert_eq!(std::fs::read(d.join("mine.txt")).unwrap(), b"user data");
        let e = OutDir::prepare(&d.join("mine.txt")).unwrap_err();
        assert!(e.to_string().contains("not a directory"), "{e}");
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_rerun_keeps_what_cellc_did_not_write_and_a_link_stays_a_link() {
        let real = tmp("kept");
        let link = tmp("kept-link");
        let mut a = OutDir::prepare(&real).unwrap();
        a.write("results.json", b"1").unwrap();
        a.commit("solve", Path::new("x.cell"), "complete").unwrap();
        // The user puts the input and a note beside the results, one in a folder.
        std::fs::write(real.join("plant.cell"), b"cell").unwrap();
        std::fs::create_dir(real.join("notes")).unwrap();
        std::fs::write(real.join("notes/today.txt"), b"note").unwrap();
        std::os::unix::fs::symlink(&real, &link).unwrap();
        let mut b = OutDir::prepare(&link).unwrap();
        b.write("results.json", b"2").unwrap();
        b.commit("solve", Path::new("plant.cell"), "complete")
            .unwrap();
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(std::fs::read(real.join("results.json")).unwrap(), b"2");
        assert_eq!(std::fs::read(real.join("plant.cell")).unwrap(), b"cell");
        assert_eq!(
            std::fs::read(real.join("notes/today.txt")).unwrap(),
            b"note"
        );
        let m: Manifest =
            serde_json::from_slice(&std::fs::read(real.join(MANIFEST)).unwrap()).unwrap();
        assert_eq!(m.files, ["results.json"]);
        // A result named like one of the user's files is refused, and nothing changes.
        let mut c = OutDir::prepare(&real).unwrap();
        let e = c.write("plant.cell", b"overwritten").unwrap_err();
        assert!(e.to_string().contains("cellc did not write"), "{e}");
        drop(c);
        assert_eq!(std::fs::read(real.join("plant.cell")).unwrap(), b"cell");
        let _ = std::fs::remove_file(&link);
        let _ = std::fs::remove_dir_all(&real);
    }
}
