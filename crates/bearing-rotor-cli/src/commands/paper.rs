//! `bearing-rotor paper [--out DIR]`: reproduces the paper's envelope
//! results (Figs. 3 and 4) with the six scenarios of `docs/design/MODEL.md` and the healthy
//! baseline, and writes a Markdown report with one figure per scenario
//! (SVG and PNG) to `DIR` (default `target/paper/`).

use std::fmt::Write as _;
use std::path::PathBuf;

use bearing_rotor_diagnosis::decision::FamilyLines;
use bearing_rotor_diagnosis::simulated::{diagnose_record, simulate_signal};
use bearing_rotor_diagnosis::{Analysis, Defect, Settings};
use bearing_rotor_scenario::Scenario;

use crate::plot::file as plot_file;
use crate::standard_output::print_line;

/// One case of the report.
pub struct PaperCase {
    /// File stem of the figure.
    pub figure: &'static str,
    /// What the paper (or `docs/design/MODEL.md`) calls it.
    pub caption: &'static str,
    pub scenario_json: &'static str,
    /// The expected verdict.
    pub expected: (&'static str, Option<&'static str>),
}

/// The six scenarios of `docs/design/MODEL.md` and the healthy bearing, in paper order.
pub const CASES: [PaperCase; 7] = [
    PaperCase {
        figure: "fig3a_weight_outer",
        caption: "Fig. 3a: weight-dominant, outer-race defect (case 1)",
        scenario_json: include_str!("../../../../scenarios/weight_outer.json"),
        expected: ("outer", Some("stationary")),
    },
    PaperCase {
        figure: "fig3b_weight_inner",
        caption: "Fig. 3b: weight-dominant, inner-race defect (case 2)",
        scenario_json: include_str!("../../../../scenarios/weight_inner.json"),
        expected: ("inner", Some("stationary")),
    },
    PaperCase {
        figure: "fig4a_unbalance_outer",
        caption: "Fig. 4a: unbalance only (equal load), outer-race defect (case 3a)",
        scenario_json: include_str!("../../../../scenarios/unbalance_outer.json"),
        expected: ("outer", Some("rotating")),
    },
    PaperCase {
        figure: "fig4b_unbalance_inner",
        caption: "Fig. 4b: unbalance only (equal load), inner-race defect (case 3a)",
        scenario_json: include_str!("../../../../scenarios/unbalance_inner.json"),
        expected: ("inner", Some("rotating")),
    },
    PaperCase {
        figure: "fig4a_spindle_outer",
        caption: "Fig. 4a, vertical spindle at 1000 rad/s: outer-race defect (case 3b)",
        scenario_json: include_str!("../../../../scenarios/spindle_outer.json"),
        expected: ("outer", Some("rotating")),
    },
    PaperCase {
        figure: "fig4b_spindle_inner",
        caption: "Fig. 4b, vertical spindle at 1000 rad/s: inner-race defect (case 3b)",
        scenario_json: include_str!("../../../../scenarios/spindle_inner.json"),
        expected: ("inner", Some("rotating")),
    },
    PaperCase {
        figure: "healthy",
        caption: "No defect, weight-dominant (case 4)",
        scenario_json: include_str!("../../../../scenarios/healthy.json"),
        expected: ("none", Some("stationary")),
    },
];

/// The signal the paper analyses: the resonator on the defective bearing.
pub const SIGNAL: &str = bearing_rotor::variables::names::RESONATOR1_AY;

/// Simulates and diagnoses one case.
pub fn run_case(case: &PaperCase) -> Result<Analysis, String> {
    // Which case failed leads the message, whatever step failed.
    let of_case = |e: &dyn std::fmt::Display| format!("{}: {e}", case.figure);
    let scenario = Scenario::parse(case.scenario_json).map_err(|e| of_case(&e))?;
    let record = simulate_signal(&scenario, SIGNAL).map_err(|e| of_case(&e))?;
    diagnose_record(&scenario, &record, None, &Settings::default(), SIGNAL).map_err(|e| of_case(&e))
}

fn report_row(case: &PaperCase, a: &Analysis) -> String {
    let e = &a.evidence;
    // Ratios of the diagnosed family only: the other family's carrier is
    // absent and its ratios mean nothing.
    let ratios = |lines: &FamilyLines, low: usize, high: usize, shown: bool| {
        if shown {
            format!(
                "{:.3}, {:.3}",
                lines.sidebands[low] / lines.carrier,
                lines.sidebands[high] / lines.carrier
            )
        } else {
            "–".to_string()
        }
    };
    let outer = a.decision.defect == Defect::Outer;
    let inner = a.decision.defect == Defect::Inner;
    let verdict = format!(
        "{} / {}",
        a.decision.defect.name(),
        a.decision.load.map_or("-", |l| l.name())
    );
    let expected = format!("{} / {}", case.expected.0, case.expected.1.unwrap_or("-"));
    let ok = if agrees(case, a) { "yes" } else { "**no**" };
    format!(
        "| {} | {:.0}–{:.0} | {:+.1} | {} | {} | {} | {verdict} | {expected} | {ok} |",
        case.figure,
        a.band_hz.0,
        a.band_hz.1,
        e.excess_band_energy_db.unwrap_or(f64::NAN),
        ratios(&e.outer, 1, 2, outer),
        ratios(&e.inner, 1, 2, inner),
        ratios(&e.inner, 0, 3, inner),
    )
}

/// Whether the verdict is the one the paper expects (`docs/design/MODEL.md#scenarios`).
fn agrees(case: &PaperCase, a: &Analysis) -> bool {
    a.decision.defect.name() == case.expected.0
        && a.decision.load.map(|l| l.name()) == case.expected.1
}

/// Reproduce the paper's envelope results (Figs. 3 and 4): simulate and
/// diagnose its scenarios and the healthy bearing, and write a Markdown
/// report with one figure per case (SVG and PNG).
#[derive(clap::Args)]
pub struct Args {
    /// Where to write report.md and the figures.
    #[arg(long, value_name = "DIR", default_value = "target/paper")]
    pub out: PathBuf,
}

/// Runs every case, writes the report and figures.
pub fn run(args: Args) -> Result<(), String> {
    let out = args.out;
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let mut report = String::new();
    let _ = writeln!(report, "# Envelope diagnosis of the paper's scenarios\n");
    let _ = writeln!(
        report,
        "Generated by `bearing-rotor paper`. Signal `{SIGNAL}`; the start-up transient is dropped \
         (10 times the model's slowest decay time, 0.114 s with Table 1); \
         the band is chosen by the SNR-weighted fast kurtogram; 4th-order Butterworth band-pass \
         forward and backward; |analytic signal| envelope; mean removed, Hann window, amplitude \
         spectrum. Each case is compared with a defect-free simulation of the same parameters \
         (\"excess\", the band energy over that baseline).\n"
    );
    let _ = writeln!(
        report,
        "| case | band [Hz] | excess [dB] | (f_o−f_s)/f_o, (f_o+f_s)/f_o | (f_i−f_s)/f_i, (f_i+f_s)/f_i | (f_i−2f_s)/f_i, (f_i+2f_s)/f_i | defect / load | expected | agrees |"
    );
    let _ = writeln!(report, "|---|---|---|---|---|---|---|---|---|");
    let mut figures = String::new();
    let mut disagreements = 0;
    for case in &CASES {
        eprintln!("paper: {}", case.caption);
        let analysis = run_case(case)?;
        let _ = writeln!(report, "{}", report_row(case, &analysis));
        if !agrees(case, &analysis) {
            disagreements += 1;
        }
        for extension in ["svg", "png"] {
            let path = out.join(format!("{}.{extension}", case.figure));
            plot_file::write(
                &path,
                &analysis,
                case.caption,
                bearing_rotor_diagnosis::DEFAULT_UNIT,
            )?;
        }
        let _ = writeln!(
            figures,
            "## {}\n\n![{}]({}.png)\n",
            case.caption, case.figure, case.figure
        );
    }
    let _ = writeln!(
        report,
        "\nRatios are line amplitudes over the carrier's (the found line within half a \
         resolution bin of the expected frequency, else the spectrum's value there).\n"
    );
    report.push_str(&figures);
    let path = out.join("report.md");
    std::fs::write(&path, report).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    print_line(&format!(
        "wrote {} and {} figures",
        path.display(),
        2 * CASES.len()
    ))?;
    if disagreements > 0 {
        return Err(format!(
            "{disagreements} case(s) disagree with the paper; see {}",
            path.display()
        ));
    }
    Ok(())
}
