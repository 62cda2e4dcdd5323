//! Numeric CSV: the one reader of sample files (`trajectory::sampled`, `cellc dynamics`).
//!
//! In: the text of a file of comma-separated numbers. Out: its data rows, each with its 1-based
//! line number, or the first problem with the line it is on. Rules: fields separated by commas,
//! spaces around them ignored; blank lines and lines starting with `#` skipped; the first other
//! line is a header when its first field is not a number (skipped, of any width); every data
//! row of the given width, each field a finite number. Read with the `csv` crate.

/// A data row.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// 1-based line number.
    pub line: usize,
    /// The row's values, all finite.
    pub values: Vec<f64>,
}

/// Why a numeric CSV was rejected; `line` is 1-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NumCsvError {
    /// A data row with the wrong number of fields.
    #[error("line {line}: {found} fields, expected {expected}")]
    Width {
        /// Line number.
        line: usize,
        /// Fields expected.
        expected: usize,
        /// Fields found.
        found: usize,
    },
    /// A field that is not a number, or not a finite one.
    #[error("line {line}, column {column}: `{text}` is not a finite number")]
    Number {
        /// Line number.
        line: usize,
        /// Column, 1-based.
        column: usize,
        /// The field's text.
        text: String,
        /// Whether it parses as a number at all (infinite or NaN).
        parses: bool,
    },
    /// Text the CSV reader cannot split into fields (such as invalid UTF-8).
    #[error("line {line}: {message}")]
    Syntax {
        /// Line number.
        line: usize,
        /// The reader's message.
        message: String,
    },
}

/// The data rows of `text`, each of `width` fields (see the module documentation).
pub fn rows(text: &str, width: usize) -> Result<Vec<Row>, NumCsvError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    let mut lines = Lines {
        text: text.as_bytes(),
        byte: 0,
        line: 1,
    };
    let mut out = Vec::new();
    let mut first = true;
    let mut record = csv::StringRecord::new();
    loop {
        let more = reader
            .read_record(&mut record)
            .map_err(|e| NumCsvError::Syntax {
                line: e.position().map_or(0, |p| lines.at(p.byte())),
                message: e.to_string(),
            })?;
        if !more {
            return Ok(out);
        }
        let line = record.position().map_or(0, |p| lines.at(p.byte()));
        let lead = record.get(0).unwrap_or("");
        if (record.len() == 1 && lead.is_empty()) || lead.starts_with('#') {
            continue; // a blank line, or an indented comment
        }
        let header = first && lead.parse::<f64>().is_err();
        first = false;
        if header {
            continue;
        }
        if record.len() != width {
            return Err(NumCsvError::Width {
                line,
                expected: width,
                found: record.len(),
            });
        }
        out.push(Row {
            line,
            values: values(&record, line)?,
        });
    }
}

/// Line numbers of byte offsets, asked for in increasing order. (The reader's own line count
/// starts a record at the blank or comment lines it skipped before it.)
struct Lines<'a> {
    text: &'a [u8],
    byte: usize,
    line: usize,
}

impl Lines<'_> {
    /// The line of the first record that starts at or after `byte`: past blank lines and lines
    /// starting with `#`.
    fn at(&mut self, byte: u64) -> usize {
        let target = usize::try_from(byte).map_or(self.text.len(), |b| b.min(self.text.len()));
        let mut b = target.max(self.byte);
        while let Some(&c) = self.text.get(b) {
            match c {
                b'\r' | b'\n' => b += 1,
                b'#' => {
                    let rest = &self.text[b..];
                    b += rest
                        .iter()
                        .position(|&c| c == b'\n')
                        .map_or(rest.len(), |i| i + 1);
                }
                _ => break,
            }
        }
        let (from, to) = (self.byte.min(b), b);
        self.line += self.text[from..to].iter().filter(|&&c| c == b'\n').count();
        self.byte = to;
        self.line
    }
}

/// The finite numbers of one record.
fn values(record: &csv::StringRecord, line: usize) -> Result<Vec<f64>, NumCsvError> {
    record
        .iter()
        .enumerate()
        .map(|(c, text)| match text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            parsed => Err(NumCsvError::Number {
                line,
                column: c + 1,
                text: text.to_string(),
                parses: parsed.is_ok(),
            }),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_comments_blanks_and_lines() {
        let text = "# exported\n t , a\n\n  \n0, 1\n  # note\n2,3\n";
        let r = rows(text, 2).unwrap();
        assert_eq!(r.len(), 2);
        assert_eq!((r[0].line, r[0].values.clone()), (5, vec![0.0, 1.0]));
        assert_eq!((r[1].line, r[1].values.clone()), (7, vec![2.0, 3.0]));
        let r = rows("\r\n# a\r\n0,1\r\n\r\n\r\n2,3", 2).unwrap();
        assert_eq!((r[0].line, r[1].line), (3, 6));
    }

    #[test]
    fn errors_carry_lines() {
        // A header of any width.
        assert_eq!(rows("t,a,b\n", 2), Ok(vec![]));
        assert!(matches!(
            rows("0,1\n\n1,2,3\n", 2),
            Err(NumCsvError::Width {
                line: 3,
                found: 3,
                ..
            })
        ));
        assert_eq!(
            rows("0,1\n1,x\n", 2),
            Err(NumCsvError::Number {
                line: 2,
                column: 2,
                text: "x".into(),
                parses: false
            })
        );
        assert!(matches!(
            rows("0,1\n1,inf\n", 2),
            Err(NumCsvError::Number {
                line: 2,
                parses: true,
                ..
            })
        ));
        // A second non-numeric line is data, not a header.
        assert!(matches!(
            rows("t,a\nu,b\n", 2),
            Err(NumCsvError::Number {
                line: 2,
                column: 1,
                ..
            })
        ));
    }
}
