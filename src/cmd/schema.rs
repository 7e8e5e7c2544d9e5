//! `polybound schema`: the JSON Schema of a report (docs/format.md, "Schemas").

use polybound_core::schema::{schema, NAMES};

#[derive(clap::Args, Debug)]
#[command(
    after_help = "Example:\n  polybound schema check > check.schema.json\n  polybound schema"
)]
pub struct SchemaArgs {
    /// The report whose schema to print; without it, the list of report names.
    #[arg(value_parser = clap::builder::PossibleValuesParser::new(NAMES.iter().map(|(n, _)| *n)))]
    pub report: Option<String>,
}

pub fn run(a: SchemaArgs) -> Result<u8, String> {
    match a.report {
        None => {
            let mut s = String::from("reports (polybound schema NAME prints one's JSON Schema):\n");
            for (name, what) in NAMES {
                s += &format!("  {name:<14} {what}\n");
            }
            crate::cmd::emit(&s);
        }
        Some(name) => {
            let v = schema(&name).ok_or_else(|| format!("no report named {name}"))?;
            let mut s = serde_json::to_string_pretty(&v).expect("schemas serialize");
            s.push('\n');
            crate::cmd::emit(&s);
        }
    }
    Ok(0)
}
