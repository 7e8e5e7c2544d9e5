//! `polybound preload FILE`: preload synthesis (not yet implemented).

use super::Common;

#[derive(clap::Args, Debug)]
pub struct PreloadArgs {
    #[command(flatten)]
    pub common: Common,
}

pub fn run(a: PreloadArgs) -> Result<u8, String> {
    Err(format!(
        "{}: `preload` is not implemented in this version",
        a.common.file.display()
    ))
}
