//! Argument parsers shared by several commands: durations and sampling periods.

/// Parses a period such as `4ms`, `0.004 s`, `250us` or a bare number of seconds.
pub fn parse_period(text: &str) -> Result<f64, String> {
    let t = text.trim();
    // The unit is the trailing run of letters (`1e-3s`: the `e` belongs to the number).
    let split = t
        .char_indices()
        .rev()
        .take_while(|(_, c)| c.is_alphabetic())
        .last()
        .map_or(t.len(), |(i, _)| i);
    let (num, unit) = t.split_at(split);
    let value: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a period (try `4ms`)"))?;
    let factor = match unit.trim() {
        "" | "s" => 1.0,
        "ms" => 1e-3,
        "us" | "µs" => 1e-6,
        other => {
            return Err(format!(
                "unknown time unit `{other}` in `{text}` (use s, ms or us)"
            ));
        }
    };
    let p = value * factor;
    if p.is_finite() && p > 0.0 {
        Ok(p)
    } else {
        Err(format!("the period must be positive, got `{text}`"))
    }
}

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
