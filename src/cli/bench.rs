//! `vocalfold bench`: the cost of one internal step at a given mesh.
use super::CliResult;

#[derive(clap::Args)]
pub struct BenchArgs {}

pub fn bench(_a: &BenchArgs) -> CliResult {
    Err("not yet".into())
}
