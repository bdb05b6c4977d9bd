//! One module per subcommand: arguments, a call into the libraries, what is printed.

pub mod bench;
pub mod body;
pub mod data;
pub mod demo;
pub mod eval;
pub mod export;
pub mod garment;
pub mod project;
pub mod render;
pub mod train;

use coerce_experiments::Progress;
use indicatif::{ProgressBar, ProgressStyle};
use std::sync::Mutex;

/// The terminal's [`Progress`]: lines on stdout, one progress bar on stderr.
#[derive(Default)]
pub struct Terminal {
    bar: Mutex<Option<ProgressBar>>,
}

impl Progress for Terminal {
    fn note(&self, line: &str) {
        let bar = self.bar.lock().unwrap_or_else(|e| e.into_inner());
        match bar.as_ref() {
            Some(b) => b.suspend(|| println!("{line}")),
            None => println!("{line}"),
        }
    }

    fn advance(&self, what: &str, done: usize, total: usize) {
        let mut bar = self.bar.lock().unwrap_or_else(|e| e.into_inner());
        let b = bar.get_or_insert_with(|| {
            let b = ProgressBar::new(total as u64);
            let style = ProgressStyle::with_template("      {msg} {bar:30} {pos}/{len}")
                .unwrap_or_else(|_| ProgressStyle::default_bar());
            b.set_style(style);
            b
        });
        b.set_message(what.to_string());
        b.set_length(total as u64);
        b.set_position(done as u64);
    }

    fn finish(&self) {
        if let Some(b) = self.bar.lock().unwrap_or_else(|e| e.into_inner()).take() {
            b.finish_and_clear();
        }
    }
}

/// Parses comma-separated or repeated split names.
pub fn splits(names: &[String]) -> anyhow::Result<Vec<coerce_sim::data::SplitName>> {
    names
        .iter()
        .map(|s| {
            s.parse()
                .map_err(|e| anyhow::anyhow!("{e} in --splits / --split"))
        })
        .collect()
}
