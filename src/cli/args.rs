//! Argument parsers shared by several commands: durations and sampling periods.

pub use cellc::parse_period;

/// [`parse_period`] for a sampling period (`--rate`): at least
/// [`cellc::MIN_CONTROLLER_PERIOD`], as the file's `controller_period`.
pub fn parse_rate(text: &str) -> Result<f64, String> {
    let p = parse_period(text)?;
    if p < cellc::MIN_CONTROLLER_PERIOD {
        return Err(format!(
            "the sampling period must be at least 0.1 ms (10 000 samples per second), got `{text}`"
        ));
    }
    Ok(p)
}
