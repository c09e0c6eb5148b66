//! The variable tables for people: `documentation/index.html` inside the FMU
//! (FMI 2.0 section 2.3 names that file as the FMU's entry documentation) and
//! `docs/reference/VARIABLES.md` in the repository, both from the variable table.

use std::fmt::Write as _;

use crate::table::{Row, Table};
use crate::xml_parts::xml_escape;

fn number(row: &Row, x: Option<f64>) -> String {
    match x {
        Some(x) if row.value_type == "Integer" => format!("{}", x as i64),
        Some(x) => format!("{x:?}"),
        None => String::new(),
    }
}

/// min, with "> 0" for strictly positive quantities.
fn lower_bound(row: &Row) -> String {
    if row.strictly_positive {
        "> 0".to_string()
    } else {
        number(row, row.min)
    }
}

/// The cells of one row: name, causality, variability, type, unit, start,
/// min, max, description.
fn cells(row: &Row) -> [String; 9] {
    [
        row.name.clone(),
        row.causality.clone(),
        row.variability.clone(),
        row.value_type.clone(),
        row.unit.clone().unwrap_or_default(),
        number(row, row.start),
        lower_bound(row),
        number(row, row.max),
        row.description.clone(),
    ]
}

const HEADER: [&str; 9] = [
    "Name",
    "Causality",
    "Variability",
    "Type",
    "Unit",
    "Start",
    "Min",
    "Max",
    "Description",
];

/// `docs/reference/VARIABLES.md`.
pub fn variables_markdown(table: &Table) -> String {
    let mut md = format!(
        "<!-- Generated from modelDescription/variables.json by build.rs; refresh with `cargo run --release -p fmu-pack -- --write-docs`. -->\n\
         # {} variables\n\n{}\n\n\
         Value references are stable; names follow FMI's structured naming convention.\n\n",
        table.model_name, table.description
    );
    md.push_str("| VR | ");
    md.push_str(&HEADER.join(" | "));
    md.push_str(" |\n|---|");
    md.push_str(&"---|".repeat(HEADER.len()));
    md.push('\n');
    for row in &table.rows {
        let cells = cells(row).map(|c| c.replace('|', "\\|"));
        let _ = writeln!(
            md,
            "| {} | `{}` | {} |",
            row.value_reference,
            cells[0],
            cells[1..].join(" | ")
        );
    }
    md
}

/// `documentation/index.html`.
/// `tool` is the generating crate and its version.
pub fn index_html(table: &Table, guid: &str, tool: &str) -> String {
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n\
         <style>body{{font-family:sans-serif}} table{{border-collapse:collapse}} td,th{{border:1px solid #999;padding:2px 6px;text-align:left}}</style>\n\
         </head>\n<body>\n<h1>{0}</h1>\n<p>{1}</p>\n<p>FMI 2.0 co-simulation, model identifier <code>{2}</code>, GUID <code>{3}</code>, {4}.</p>\n\
         <table>\n<tr><th>VR</th>",
        xml_escape(&table.model_name),
        xml_escape(&table.description),
        xml_escape(&table.model_identifier),
        guid,
        xml_escape(tool),
    );
    for h in HEADER {
        let _ = write!(html, "<th>{h}</th>");
    }
    html.push_str("</tr>\n");
    for row in &table.rows {
        let _ = write!(html, "<tr><td>{}</td>", row.value_reference);
        for cell in cells(row) {
            let _ = write!(html, "<td>{}</td>", xml_escape(&cell));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</table>\n</body>\n</html>\n");
    html
}
