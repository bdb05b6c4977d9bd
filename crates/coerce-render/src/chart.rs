//! Grouped bar charts as SVG, for the energy comparisons of the paper's Figs. 5 and 9.
//!
//! SVG keeps the text as text (the viewer renders it), so no font is needed here. `plotters`
//! was considered: its text layout needs a font backend even for SVG output (font-kit with the
//! system's fontconfig, or a bundled TTF), which a headless CI machine need not have, for what
//! is a few rectangles and labels.

use crate::RenderError;
use std::fmt::Write;

/// A grouped bar chart: one group per category (for example "stretching", "compression"), one
/// bar per series in each group (for example "ground truth", "network", "postprocess").
#[derive(Clone, Debug)]
pub struct BarChart {
    /// Title above the chart.
    pub title: String,
    /// Label of the value axis.
    pub y_label: String,
    /// Names of the series, in bar order within each group.
    pub series: Vec<String>,
    /// `(category, one value per series)`.
    pub groups: Vec<(String, Vec<f64>)>,
}

/// Colours of the series, cycled.
const COLOURS: [&str; 6] = [
    "#4d4d4d", "#d95f02", "#1b9e77", "#7570b3", "#e7298a", "#66a61e",
];

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// A "nice" upper bound of the axis (1, 2 or 5 times a power of ten) and its tick step.
fn nice_max(v: f64) -> (f64, f64) {
    if !(v > 0.0) {
        return (1.0, 0.2);
    }
    let p = 10f64.powf(v.log10().floor());
    for m in [1.0, 2.0, 5.0, 10.0] {
        if v <= m * p * (1.0 + 1e-12) {
            return (m * p, m * p / 5.0);
        }
    }
    (10.0 * p, 2.0 * p)
}

/// Where everything of a chart goes (pixels), and its value scale.
struct Layout {
    /// The top of the value axis and its tick step.
    top: f64,
    step: f64,
    bar_w: f64,
    gap: f64,
    group_w: f64,
    left: f64,
    right: f64,
    top_m: f64,
    plot_h: f64,
    width: f64,
    height: f64,
}

impl Layout {
    /// The vertical pixel of value `v`.
    fn y(&self, v: f64) -> f64 {
        self.top_m + self.plot_h * (1.0 - v / self.top)
    }
}

impl BarChart {
    /// The chart as an SVG document. Every value must be finite and ≥ 0, and every group
    /// must have one value per series.
    pub fn to_svg(&self) -> Result<String, RenderError> {
        self.validate()?;
        let l = self.layout();
        let mut s = String::new();
        let _ = writeln!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.0}" height="{:.0}" font-family="sans-serif" font-size="12">"#,
            l.width, l.height
        );
        let _ = writeln!(
            s,
            r#"<rect width="100%" height="100%" fill="white"/><text x="{:.1}" y="22" font-size="14" text-anchor="middle">{}</text>"#,
            l.width / 2.0,
            escape(&self.title)
        );
        self.axis(&mut s, &l);
        self.bars(&mut s, &l);
        self.legend(&mut s, &l);
        s.push_str("</svg>\n");
        Ok(s)
    }

    fn validate(&self) -> Result<(), RenderError> {
        let ns = self.series.len();
        if ns == 0 || self.groups.is_empty() {
            return Err(RenderError::Size(
                "a bar chart needs series and groups".into(),
            ));
        }
        for (name, v) in &self.groups {
            if v.len() != ns {
                return Err(RenderError::Size(format!(
                    "group {name:?}: {} values for {ns} series",
                    v.len()
                )));
            }
            if v.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
                return Err(RenderError::Size(format!(
                    "group {name:?}: values must be finite and ≥ 0"
                )));
            }
        }
        Ok(())
    }

    fn layout(&self) -> Layout {
        let ns = self.series.len();
        let vmax = self
            .groups
            .iter()
            .flat_map(|(_, v)| v.iter().copied())
            .fold(0.0, f64::max);
        let (top, step) = nice_max(vmax);
        let (bar_w, gap) = (28.0, 36.0);
        let group_w = ns as f64 * bar_w + gap;
        // the legend's width from its longest name (about 7 px per character at 12 px)
        let longest = self
            .series
            .iter()
            .map(|n| n.chars().count())
            .max()
            .unwrap_or(0);
        let (left, right, top_m, plot_h) = (80.0, 50.0 + 7.0 * longest as f64, 40.0, 260.0);
        Layout {
            top,
            step,
            bar_w,
            gap,
            group_w,
            left,
            right,
            top_m,
            plot_h,
            width: left + self.groups.len() as f64 * group_w + right,
            height: top_m + plot_h + 50.0,
        }
    }

    /// The ticks, the grid and the axis label.
    fn axis(&self, s: &mut String, l: &Layout) {
        let mut t = 0.0;
        while t <= l.top * (1.0 + 1e-9) {
            let yy = l.y(t);
            let _ = writeln!(
                s,
                r##"<line x1="{}" x2="{:.1}" y1="{yy:.1}" y2="{yy:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"##,
                l.left,
                l.width - l.right,
                l.left - 6.0,
                yy + 4.0,
                fmt_tick(t)
            );
            t += l.step;
        }
        let _ = writeln!(
            s,
            r#"<text transform="translate(18 {:.1}) rotate(-90)" text-anchor="middle">{}</text>"#,
            l.top_m + l.plot_h / 2.0,
            escape(&self.y_label)
        );
    }

    /// The bars of every group with the group's name, and the base line.
    fn bars(&self, s: &mut String, l: &Layout) {
        let ns = self.series.len();
        for (g, (name, vals)) in self.groups.iter().enumerate() {
            let x0 = l.left + l.gap / 2.0 + g as f64 * l.group_w;
            for (k, &v) in vals.iter().enumerate() {
                let x = x0 + k as f64 * l.bar_w;
                let _ = writeln!(
                    s,
                    r#"<rect x="{x:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="{}"><title>{}: {v:.4e}</title></rect>"#,
                    l.y(v),
                    l.bar_w - 3.0,
                    l.y(0.0) - l.y(v),
                    COLOURS[k % COLOURS.len()],
                    escape(&self.series[k])
                );
            }
            let _ = writeln!(
                s,
                r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
                x0 + ns as f64 * l.bar_w / 2.0,
                l.y(0.0) + 18.0,
                escape(name)
            );
        }
        let _ = writeln!(
            s,
            r##"<line x1="{}" x2="{:.1}" y1="{:.1}" y2="{:.1}" stroke="#000"/>"##,
            l.left,
            l.width - l.right,
            l.y(0.0),
            l.y(0.0)
        );
    }

    /// The legend: a swatch and a name per series.
    fn legend(&self, s: &mut String, l: &Layout) {
        for (k, name) in self.series.iter().enumerate() {
            let ly = l.top_m + 10.0 + 20.0 * k as f64;
            let lx = l.width - l.right + 16.0;
            let _ = writeln!(
                s,
                r#"<rect x="{lx:.1}" y="{:.1}" width="12" height="12" fill="{}"/><text x="{:.1}" y="{:.1}">{}</text>"#,
                ly - 10.0,
                COLOURS[k % COLOURS.len()],
                lx + 18.0,
                ly,
                escape(name)
            );
        }
    }
}

fn fmt_tick(t: f64) -> String {
    if t == 0.0 {
        "0".into()
    } else if (1e-2..1e4).contains(&t.abs()) {
        format!("{}", (t * 1e6).round() / 1e6)
    } else {
        format!("{t:.1e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bars_scale_with_their_values_and_bad_input_is_refused() {
        let c = BarChart {
            title: "energies".into(),
            y_label: "J".into(),
            series: vec!["truth".into(), "net".into()],
            groups: vec![
                ("stretching".into(), vec![1.0, 3.0]),
                ("compression".into(), vec![0.5, 0.0]),
            ],
        };
        let svg = c.to_svg().unwrap();
        // bar heights: the axis top is 5 (nice bound of 3), the plot 260 px high
        let heights: Vec<f64> = svg
            .lines()
            .filter(|l| l.starts_with("<rect x=") && l.contains("<title>"))
            .map(|l| {
                let h = l.split("height=\"").nth(1).unwrap();
                h[..h.find('"').unwrap()].parse().unwrap()
            })
            .collect();
        assert_eq!(heights.len(), 4);
        for (h, v) in heights.iter().zip([1.0, 3.0, 0.5, 0.0]) {
            assert!((h - 260.0 * v / 5.0).abs() < 0.1, "{h} for {v}");
        }
        assert!(svg.contains("stretching") && svg.contains("truth"));
        let mut bad = c.clone();
        bad.groups[1].1.push(1.0);
        assert!(bad.to_svg().is_err());
        bad.groups[1].1 = vec![f64::NAN, 1.0];
        assert!(bad.to_svg().is_err());
        assert_eq!(nice_max(3.0), (5.0, 1.0));
        assert_eq!(nice_max(0.012), (0.02, 0.004));
    }
}
