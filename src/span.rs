//! Source positions: byte spans into the files of a [`SourceMap`].
//!
//! A [`Span`] is two byte offsets and the file they point into; line and column are computed only
//! when a diagnostic is rendered (see [`crate::diagnostic`]).

use std::path::{Path, PathBuf};

/// Index of a source file in a [`SourceMap`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct FileId(pub u32);

/// A half-open byte range `start..end` in one source file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    /// The file the offsets point into.
    pub file: FileId,
    /// First byte of the span.
    pub start: u32,
    /// One past the last byte of the span.
    pub end: u32,
}

impl Span {
    /// A span from byte offsets in `file`.
    pub fn new(file: FileId, start: usize, end: usize) -> Self {
        let clamp = |x: usize| u32::try_from(x).unwrap_or(u32::MAX);
        Span {
            file,
            start: clamp(start),
            end: clamp(end.max(start)),
        }
    }

    /// The smallest span covering both `self` and `other` (same file assumed).
    pub fn join(self, other: Span) -> Span {
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    /// The byte range, for slicing the source text.
    pub fn range(self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }
}

/// One loaded source file.
#[derive(Debug, Clone)]
pub struct SourceFile {
    /// The path as the user (or the including file) wrote it.
    pub name: String,
    /// The path resolved against the including file's directory.
    pub path: PathBuf,
    /// The file's text (lossily decoded when it was not UTF-8; lowering reports that).
    pub text: String,
}

/// A place in a source file as a reader names it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The file's name as written.
    pub file: String,
    /// Line, 1-based.
    pub line: usize,
    /// Column in characters, 1-based.
    pub column: usize,
}

/// Every source file of a cell, in the order they were loaded.
#[derive(Debug, Clone, Default)]
pub struct SourceMap {
    /// The files; a [`FileId`] indexes this vector.
    pub files: Vec<SourceFile>,
}

impl SourceMap {
    /// Adds a file and returns its id.
    pub fn add(
        &mut self,
        name: impl Into<String>,
        path: impl Into<PathBuf>,
        text: String,
    ) -> FileId {
        let id = FileId(u32::try_from(self.files.len()).unwrap_or(u32::MAX));
        self.files.push(SourceFile {
            name: name.into(),
            path: path.into(),
            text,
        });
        id
    }

    /// The file with the given id, if any.
    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(id.0 as usize)
    }

    /// Where `span` starts, as the rendered diagnostics write it: the file's name, and the
    /// 1-based line and column (in characters). `None` for a span outside every file.
    pub fn location(&self, span: Span) -> Option<Location> {
        let file = self.get(span.file)?;
        let start = (span.start as usize).min(file.text.len());
        let before = file.text.get(..start)?;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Some(Location {
            file: file.name.clone(),
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
        })
    }

    /// The directory that relative paths written in `id` resolve against.
    pub fn dir_of(&self, id: FileId) -> &Path {
        self.get(id)
            .and_then(|f| f.path.parent())
            .unwrap_or_else(|| Path::new("."))
    }
}
