//! `polybound plot FILE -o OUT.svg`: pictures (not yet implemented).

use super::Common;

#[derive(clap::Args, Debug)]
pub struct PlotArgs {
    #[command(flatten)]
    pub common: Common,
}

pub fn run(a: PlotArgs) -> Result<u8, String> {
    Err(format!(
        "{}: `plot` is not implemented in this version",
        a.common.file.display()
    ))
}
