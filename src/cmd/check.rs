//! `polybound check FILE`: fixture sign-off (not yet implemented).

use super::Common;

#[derive(clap::Args, Debug)]
pub struct CheckArgs {
    #[command(flatten)]
    pub common: Common,
}

pub fn run(a: CheckArgs) -> Result<u8, String> {
    Err(format!(
        "{}: `check` is not implemented in this version",
        a.common.file.display()
    ))
}
