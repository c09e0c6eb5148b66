//! The diagnosis figure: envelope spectrum (top) with the expected family
//! markers and labelled lines, band-passed signal (bottom).

use super::axis::{nice_ticks, tick_label};
use super::svg::Svg;
use bearing_rotor_diagnosis::families::{Combination, Family};
use bearing_rotor_diagnosis::{Analysis, Defect};

const WIDTH: f64 = 1000.0;
const HEIGHT: f64 = 680.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 20.0;
const OUTER_COLOUR: &str = "#1f5fbf";
const INNER_COLOUR: &str = "#c0392b";
const SHAFT_COLOUR: &str = "#7f7f7f";

/// A plotting rectangle mapping data ranges to pixels.
struct Panel {
    x: f64,
    y: f64,
    w: f64,
    h: f64,
    x_range: (f64, f64),
    y_range: (f64, f64),
}

impl Panel {
    fn px(&self, x: f64) -> f64 {
        self.x + (x - self.x_range.0) / (self.x_range.1 - self.x_range.0) * self.w
    }
    fn py(&self, y: f64) -> f64 {
        self.y + self.h - (y - self.y_range.0) / (self.y_range.1 - self.y_range.0) * self.h
    }

    fn axes(&self, svg: &mut Svg, x_label: &str, y_label: &str) {
        svg.rect(self.x, self.y, self.w, self.h, "none", "#333");
        for t in nice_ticks(self.x_range.0, self.x_range.1, 10) {
            let x = self.px(t);
            svg.line(
                x,
                self.y + self.h,
                x,
                self.y + self.h + 5.0,
                "#333",
                1.0,
                "",
            );
            svg.text(
                x,
                self.y + self.h + 19.0,
                12.0,
                "middle",
                "#333",
                0.0,
                &tick_label(t),
            );
        }
        for t in nice_ticks(self.y_range.0, self.y_range.1, 5) {
            let y = self.py(t);
            svg.line(self.x - 5.0, y, self.x, y, "#333", 1.0, "");
            svg.line(self.x, y, self.x + self.w, y, "#e6e6e6", 1.0, "");
            svg.text(
                self.x - 8.0,
                y + 4.0,
                12.0,
                "end",
                "#333",
                0.0,
                &tick_label(t),
            );
        }
        svg.text(
            self.x + self.w / 2.0,
            self.y + self.h + 38.0,
            13.0,
            "middle",
            "#000",
            0.0,
            x_label,
        );
        svg.text(
            self.x - 62.0,
            self.y + self.h / 2.0,
            13.0,
            "middle",
            "#000",
            -90.0,
            y_label,
        );
    }
}

/// Reduces a trace to at most two points (min and max) per pixel column.
fn min_max_trace(panel: &Panel, xs: impl Iterator<Item = (f64, f64)>) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut column = f64::NAN;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (x, y) in xs {
        let c = panel.px(x).floor();
        if c != column {
            if lo.is_finite() {
                out.push((column, panel.py(lo)));
                out.push((column, panel.py(hi)));
            }
            column = c;
            lo = y;
            hi = y;
        } else {
            lo = lo.min(y);
            hi = hi.max(y);
        }
    }
    if lo.is_finite() {
        out.push((column, panel.py(lo)));
        out.push((column, panel.py(hi)));
    }
    out
}

/// A unit as typed (`m/s^2`) as it is printed (`m/s²`).
fn display_unit(unit: &str) -> String {
    unit.replace("^2", "²").replace("^3", "³")
}

fn colour(family: Family) -> &'static str {
    match family {
        Family::Outer => OUTER_COLOUR,
        Family::Inner => INNER_COLOUR,
        Family::Shaft => SHAFT_COLOUR,
    }
}

/// The figure of `analysis` as SVG text, headed by `title`.
pub fn diagnosis_figure(analysis: &Analysis, title: &str, unit: &str) -> String {
    let unit = display_unit(unit);
    let mut svg = Svg::new(WIDTH, HEIGHT);
    let f = &analysis.frequencies;
    let decision = &analysis.decision;
    svg.text(LEFT, 24.0, 16.0, "start", "#000", 0.0, title);
    svg.text(
        LEFT,
        44.0,
        13.0,
        "start",
        "#333",
        0.0,
        &format!(
            "defect: {} · load: {} · band {:.0}–{:.0} Hz{} · f_s {:.3} Hz · f_o {:.3} Hz · f_i {:.3} Hz",
            decision.defect.name(),
            decision.load.map_or("-", |l| l.name()),
            analysis.band_hz.0,
            analysis.band_hz.1,
            analysis
                .evidence
                .excess_band_energy_db
                .map_or(String::new(), |db| format!(", {db:+.1} dB over defect-free")),
            f.shaft_hz,
            f.outer_race_hz,
            f.inner_race_hz
        ),
    );

    // Envelope spectrum.
    let spectrum = &analysis.spectrum;
    let max_hz = spectrum.max_frequency();
    let peak = spectrum
        .amplitude
        .iter()
        .cloned()
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let top = Panel {
        x: LEFT,
        y: 90.0,
        w: WIDTH - LEFT - RIGHT,
        h: 330.0,
        x_range: (0.0, max_hz),
        y_range: (0.0, 1.22 * peak),
    };
    // Expected members of the diagnosed family (both families when no
    // defect is found): carriers n f_b dashed, f_s sidebands dotted.
    let families: Vec<(Family, f64)> = match decision.defect {
        Defect::Outer => vec![(Family::Outer, f.outer_race_hz)],
        Defect::Inner => vec![(Family::Inner, f.inner_race_hz)],
        // The ball family is not a race family: its comb is in the report.
        Defect::Ball => Vec::new(),
        Defect::None => vec![
            (Family::Outer, f.outer_race_hz),
            (Family::Inner, f.inner_race_hz),
        ],
    };
    for &(family, base) in &families {
        let mut n = 1;
        while n as f64 * base <= max_hz {
            for m in -2..=2 {
                let c = Combination::new(family, n, m, f);
                if c.frequency_hz <= 0.0 || c.frequency_hz > max_hz {
                    continue;
                }
                let x = top.px(c.frequency_hz);
                let (dash, width) = if m == 0 { ("6,3", 1.2) } else { ("2,3", 0.8) };
                svg.line(x, top.y, x, top.y + top.h, colour(family), width, dash);
            }
            n += 1;
        }
    }
    top.axes(
        &mut svg,
        "envelope frequency [Hz]",
        &format!("envelope amplitude [{unit}]"),
    );
    let trace = min_max_trace(
        &top,
        spectrum
            .amplitude
            .iter()
            .enumerate()
            .map(|(k, &a)| (spectrum.frequency(k), a)),
    );
    svg.polyline(&trace, "#000", 1.0);
    // Labels of the strongest lines, placed above their peaks.
    let mut labelled: Vec<_> = analysis.lines.iter().take(16).collect();
    labelled.sort_by(|a, b| a.peak.frequency_hz.total_cmp(&b.peak.frequency_hz));
    for line in labelled {
        let x = top.px(line.peak.frequency_hz);
        let y = top.py(line.peak.amplitude) - 6.0;
        let (text, fill) = match line.combination {
            Some(c) => (c.label(), colour(c.family)),
            None => ("?".to_string(), "#000"),
        };
        svg.text(x + 4.0, y, 11.0, "start", fill, -60.0, &text);
    }
    // Legend.
    let legend_y = 70.0;
    for (i, (name, family)) in [
        ("outer family |n f_o + m f_s|", Family::Outer),
        ("inner family |n f_i + m f_s|", Family::Inner),
    ]
    .iter()
    .filter(|(_, family)| families.iter().any(|(f, _)| f == family))
    .enumerate()
    {
        let x = LEFT + 10.0 + 300.0 * i as f64;
        svg.line(
            x,
            legend_y - 4.0,
            x + 30.0,
            legend_y - 4.0,
            colour(*family),
            1.5,
            "6,3",
        );
        svg.text(
            x + 36.0,
            legend_y,
            12.0,
            "start",
            colour(*family),
            0.0,
            name,
        );
    }
    svg.text(
        LEFT + 620.0,
        legend_y,
        12.0,
        "start",
        "#333",
        0.0,
        "dashed: n f_b · dotted: n f_b ± f_s, n f_b ± 2f_s",
    );

    // Band-passed signal over three shaft revolutions: the load-zone
    // modulation repeats once per revolution.
    let signal = &analysis.band_passed;
    let fs = analysis.sample_rate_hz;
    let shown = ((3.0 / f.shaft_hz) * fs).round() as usize;
    let shown = shown.clamp(2, signal.len());
    let extreme = signal[..shown]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    let t0 = analysis.start_time_s;
    let bottom = Panel {
        x: LEFT,
        y: 490.0,
        w: WIDTH - LEFT - RIGHT,
        h: 140.0,
        x_range: (t0, t0 + shown as f64 / fs),
        y_range: (-1.1 * extreme, 1.1 * extreme),
    };
    bottom.axes(&mut svg, "time [s]", &format!("band-passed [{unit}]"));
    let trace = min_max_trace(
        &bottom,
        signal[..shown]
            .iter()
            .enumerate()
            .map(|(k, &v)| (t0 + k as f64 / fs, v)),
    );
    svg.polyline(&trace, "#2c7a2c", 0.8);
    svg.finish()
}
