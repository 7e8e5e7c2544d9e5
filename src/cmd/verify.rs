//! `polybound verify CERT`: certificate re-check (not yet implemented).

use super::Common;

#[derive(clap::Args, Debug)]
pub struct VerifyArgs {
    #[command(flatten)]
    pub common: Common,
}

pub fn run(a: VerifyArgs) -> Result<u8, String> {
    Err(format!(
        "{}: `verify` is not implemented in this version",
        a.common.file.display()
    ))
}
