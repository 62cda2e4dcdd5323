//! SVG line charts: energy functions (paper Fig. 4), power profiles (Fig. 3), convergence
//! studies (Fig. 6).
//!
//! In: a [`LineChart`] — title, axis labels, named series of (x, y) points. Out: a complete,
//! deterministic SVG document (fixed float formatting, series in the given order).
//!
//! The SVG is written by hand rather than through plotters: plotters' `ab_glyph` text backend
//! needs a registered font file to measure text, and the repository ships none. Here the
//! `<text>` elements are left to the viewer's fonts, and the output is byte-identical across
//! runs and machines.

use std::fmt::Write as _;

/// How a series is stroked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// Solid line.
    Solid,
    /// Dashed line.
    Dashed,
    /// Dotted line.
    Dotted,
}

/// One named line of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label.
    pub name: String,
    /// Points; non-finite values break the line.
    pub points: Vec<(f64, f64)>,
    /// Stroke pattern.
    pub dash: Dash,
}

/// A line chart with linear or logarithmic y axis.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label (with unit).
    pub x_label: String,
    /// y-axis label (with unit).
    pub y_label: String,
    /// Series in legend order.
    pub series: Vec<Series>,
    /// Logarithmic y axis (non-positive values are dropped).
    pub log_y: bool,
}

const W: f64 = 720.0;
const H: f64 = 450.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 40.0;
const BOTTOM: f64 = 60.0;
const COLORS: [&str; 6] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
];

/// "Nice" tick step for a range spanning `span` with about `n` ticks.
fn tick_step(span: f64, n: f64) -> f64 {
    let raw = span / n;
    let mag = 10f64.powf(raw.log10().floor());
    let f = raw / mag;
    let nice = if f < 1.5 {
        1.0
    } else if f < 3.0 {
        2.0
    } else if f < 7.0 {
        5.0
    } else {
        10.0
    };
    nice * mag
}

fn fmt_tick(v: f64, step: f64) -> String {
    let digits = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let s = format!("{v:.digits$}");
    if s == "-0" { "0".into() } else { s }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The plotted ranges (y as plotted: `log10 y` on a log axis) and the plot area's size.
struct Axes {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
    /// Plot area width and height, px.
    pw: f64,
    ph: f64,
}

impl Axes {
    fn px(&self, x: f64) -> f64 {
        LEFT + (x - self.x0) / (self.x1 - self.x0) * self.pw
    }

    fn py(&self, y: f64) -> f64 {
        TOP + self.ph - (y - self.y0) / (self.y1 - self.y0) * self.ph
    }
}

impl LineChart {
    /// Renders the chart as an SVG document.
    pub fn to_svg(&self) -> String {
        let a = self.axes();
        let mut o = String::new();
        let _ = writeln!(
            o,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="12">"#
        );
        let _ = writeln!(o, r#"<rect width="{W}" height="{H}" fill="white"/>"#);
        let _ = writeln!(
            o,
            r#"<text x="{:.1}" y="24" text-anchor="middle" font-size="15">{}</text>"#,
            W / 2.0,
            escape(&self.title)
        );
        self.x_grid(&mut o, &a);
        self.y_grid(&mut o, &a);
        self.frame_and_labels(&mut o, &a);
        for (n, s) in self.series.iter().enumerate() {
            self.series_path(&mut o, &a, n, s);
        }
        o.push_str("</svg>\n");
        o
    }

    /// `y` as plotted.
    fn ty(&self, y: f64) -> f64 {
        if self.log_y { y.log10() } else { y }
    }

    /// A point that can be drawn (finite; positive on a log axis).
    fn usable(&self, &(x, y): &(f64, f64)) -> bool {
        x.is_finite() && y.is_finite() && (!self.log_y || y > 0.0)
    }

    /// The ranges of every usable point, widened where empty and padded on a linear y axis
    /// (down to 0 when the data are positive).
    fn axes(&self) -> Axes {
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for s in &self.series {
            for p in s.points.iter().filter(|p| self.usable(p)) {
                x0 = x0.min(p.0);
                x1 = x1.max(p.0);
                y0 = y0.min(self.ty(p.1));
                y1 = y1.max(self.ty(p.1));
            }
        }
        if !x0.is_finite() {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        if x1 - x0 <= 0.0 {
            x1 = x0 + 1.0;
        }
        if y1 - y0 <= 0.0 {
            y0 -= 0.5;
            y1 += 0.5;
        }
        if !self.log_y {
            let pad = 0.05 * (y1 - y0);
            y1 += pad;
            if y0 < 0.0 || y0 - pad >= 0.0 {
                y0 -= pad;
            } else {
                y0 = 0.0;
            }
        }
        let (pw, ph) = (W - LEFT - RIGHT, H - TOP - BOTTOM);
        Axes {
            x0,
            x1,
            y0,
            y1,
            pw,
            ph,
        }
    }

    /// Vertical grid lines and x ticks.
    fn x_grid(&self, o: &mut String, a: &Axes) {
        let xs = tick_step(a.x1 - a.x0, 8.0);
        let mut x = (a.x0 / xs).ceil() * xs;
        while x <= a.x1 + 1e-9 * xs {
            let sx = a.px(x);
            let _ = writeln!(
                o,
                r##"<line x1="{sx:.1}" y1="{TOP:.1}" x2="{sx:.1}" y2="{:.1}" stroke="#e0e0e0"/>"##,
                TOP + a.ph
            );
            let _ = writeln!(
                o,
                r#"<text x="{sx:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
                TOP + a.ph + 16.0,
                fmt_tick(x, xs)
            );
            x += xs;
        }
    }

    /// Horizontal grid lines and y ticks: decades on a log axis, nice steps otherwise.
    fn y_grid(&self, o: &mut String, a: &Axes) {
        let line = |o: &mut String, sy: f64, label: String| {
            let _ = writeln!(
                o,
                r##"<line x1="{LEFT:.1}" y1="{sy:.1}" x2="{:.1}" y2="{sy:.1}" stroke="#e0e0e0"/>"##,
                LEFT + a.pw
            );
            let _ = writeln!(
                o,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="end">{label}</text>"#,
                LEFT - 6.0,
                sy + 4.0,
            );
        };
        if self.log_y {
            let mut e = a.y0.floor();
            while e <= a.y1 + 1e-9 {
                if e >= a.y0 - 1e-9 {
                    line(o, a.py(e), format!("1e{}", e as i64));
                }
                e += 1.0;
            }
        } else {
            let ys = tick_step(a.y1 - a.y0, 6.0);
            let mut y = (a.y0 / ys).ceil() * ys;
            while y <= a.y1 + 1e-9 * ys {
                line(o, a.py(y), fmt_tick(y, ys));
                y += ys;
            }
        }
    }

    /// The plot area's frame and the axis labels.
    fn frame_and_labels(&self, o: &mut String, a: &Axes) {
        let (pw, ph) = (a.pw, a.ph);
        let _ = writeln!(
            o,
            r##"<rect x="{LEFT:.1}" y="{TOP:.1}" width="{pw:.1}" height="{ph:.1}" fill="none" stroke="#000"/>"##
        );
        let _ = writeln!(
            o,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            LEFT + pw / 2.0,
            H - 18.0,
            escape(&self.x_label)
        );
        let _ = writeln!(
            o,
            r#"<text x="18" y="{:.1}" text-anchor="middle" transform="rotate(-90 18 {:.1})">{}</text>"#,
            TOP + ph / 2.0,
            TOP + ph / 2.0,
            escape(&self.y_label)
        );
    }

    /// Series `n`: its path (broken where a point cannot be drawn) and its legend entry.
    fn series_path(&self, o: &mut String, a: &Axes, n: usize, s: &Series) {
        let color = COLORS[n % COLORS.len()];
        let dash = match s.dash {
            Dash::Solid => "",
            Dash::Dashed => r#" stroke-dasharray="8 4""#,
            Dash::Dotted => r#" stroke-dasharray="2 3""#,
        };
        let mut d = String::new();
        let mut pen_down = false;
        for p in &s.points {
            if !self.usable(p) {
                pen_down = false;
                continue;
            }
            let _ = write!(
                d,
                "{}{:.2},{:.2} ",
                if pen_down { "L" } else { "M" },
                a.px(p.0),
                a.py(self.ty(p.1))
            );
            pen_down = true;
        }
        if !d.is_empty() {
            let _ = writeln!(
                o,
                r#"<path d="{}" fill="none" stroke="{color}" stroke-width="1.8"{dash}/>"#,
                d.trim_end()
            );
        }
        let ly = TOP + 16.0 + 18.0 * n as f64;
        let lx = LEFT + a.pw - 170.0;
        let _ = writeln!(
            o,
            r#"<line x1="{lx:.1}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{color}" stroke-width="1.8"{dash}/>"#,
            lx + 28.0
        );
        let _ = writeln!(
            o,
            r#"<text x="{:.1}" y="{:.1}">{}</text>"#,
            lx + 34.0,
            ly + 4.0,
            escape(&s.name)
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice() {
        assert_eq!(tick_step(10.0, 5.0), 2.0);
        assert_eq!(tick_step(0.7, 7.0), 0.1);
        assert_eq!(tick_step(300.0, 6.0), 50.0);
    }

    #[test]
    fn svg_maps_points_into_the_plot_area() {
        let c = LineChart {
            title: "a < b".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            series: vec![Series {
                name: "s".into(),
                points: vec![(0.0, 0.0), (1.0, 1.0), (2.0, f64::NAN), (3.0, 2.0)],
                dash: Dash::Solid,
            }],
            log_y: false,
        };
        let svg = c.to_svg();
        assert!(svg.starts_with("<svg") && svg.ends_with("</svg>\n"));
        assert!(svg.contains("a &lt; b"));
        // x = 0 maps to the left edge; the NaN breaks the line into two pieces.
        assert!(svg.contains(&format!("M{LEFT:.2},")));
        assert_eq!(svg.matches(" M").count() + svg.matches("\"M").count(), 2);
        assert_eq!(svg, c.to_svg());
    }
}
